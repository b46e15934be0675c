# expect: 15:23 once-reads-frame
version: 1
resources:
  a: {type: texture, format: rgba8}
  b: {type: texture, format: rgba8}
passes:
  every_frame:
    kind: fullscreen
    fragment: fill.frag
    color: [{target: a}]
  precompute:
    kind: fullscreen
    once: true
    fragment: blit.frag
    samplers: {u_src: a}
    color: [{target: b}]
outputs: {color: b}
