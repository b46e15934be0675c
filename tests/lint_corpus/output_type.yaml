# expect: 9:22 output-type
version: 1
resources:
  out: {type: texture, format: rgba16f}
passes:
  ids:
    kind: fullscreen
    fragment: uint_out.frag
    color: [{target: out}]
outputs: {color: out}
