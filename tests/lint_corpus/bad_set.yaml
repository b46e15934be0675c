# expect: --set:1:1 bad-set
# args: --set blur.size=abc
version: 1
params:
  blur.size: {type: int, default: 4, min: 1, max: 16}
resources:
  out: {type: texture, format: rgba8}
passes:
  fill:
    kind: fullscreen
    fragment: fill.frag
    defines: {BLUR: "${blur.size}"}
    color: [{target: out}]
outputs: {color: out}
