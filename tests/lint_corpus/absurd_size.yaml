# expect: 6:47 bad-size
version: 1
params:
  upscale: {type: float, default: 200.0}
resources:
  out: {type: texture, format: rgba8, scale: "${upscale}"}
passes:
  fill: {kind: fullscreen, fragment: fill.frag, color: [{target: out}]}
outputs: {color: out}
