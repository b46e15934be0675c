# expect: 5:5 invalid-value
version: 1
params:
  blur.size:
    type: int
    default: 40
    min: 1
    max: 16
resources:
  out: {type: texture, format: rgba8}
passes:
  fill: {kind: fullscreen, fragment: fill.frag, color: [{target: out}]}
outputs: {color: out}
