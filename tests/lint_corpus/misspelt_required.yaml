# expect: 8:5 unknown-key
version: 1
resources:
  out: {type: texture, format: rgba16f}
passes:
  fill:
    kind: fullscreen
    fragmnet: fill.frag
    color: [{target: out}]
outputs: {color: out}
