# expect: 8:15 missing-shader
version: 1
resources:
  out: {type: texture, format: rgba8}
passes:
  fill:
    kind: fullscreen
    fragment: does_not_exist.frag
    color: [{target: out}]
outputs: {color: out}
