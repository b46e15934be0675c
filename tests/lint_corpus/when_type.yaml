# expect: 13:11 when-type
version: 1
params:
  glow.threshold: {type: float, default: 0.8}
resources:
  out: {type: texture, format: rgba8}
  extra: {type: texture, format: rgba8}
passes:
  fill:
    kind: fullscreen
    fragment: fill.frag
    color: [{target: extra}]
    when: glow.threshold
  show:
    kind: fullscreen
    fragment: fill.frag
    color: [{target: out}]
outputs: {color: out, aovs: {extra: {texture: extra}}}
