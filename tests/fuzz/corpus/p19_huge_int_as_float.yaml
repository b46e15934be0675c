# A number field (a float or an expression) given an integer too large for any float: it was an internal
# error (OverflowError in the value validator) found by the fuzz suite on a mutated bloom fragment.
# fuzz(1,2): lint {input}
# fuzz(1,2): plan {input}
version: 1
resources:
  out: {type: texture, format: rgba16f, scale: 99999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999}
passes:
  fill: {kind: fullscreen, fragment: lib/fullscreen.vert, color: [{target: out}]}
outputs: {color: out}
