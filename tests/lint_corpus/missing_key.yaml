# expect: 7:5 missing-key
version: 1
resources:
  out: {type: texture, format: rgba8}
passes:
  fill:
    kind: fullscreen
    color: [{target: out}]
outputs: {color: out}
