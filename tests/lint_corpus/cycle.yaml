# expect: 7:3 cycle
version: 1
resources:
  a: {type: texture, format: rgba8}
  b: {type: texture, format: rgba8}
passes:
  first:
    kind: fullscreen
    fragment: blit.frag
    samplers: {u_src: b}
    color: [{target: a}]
  second:
    kind: fullscreen
    fragment: blit.frag
    samplers: {u_src: a}
    color: [{target: b}]
outputs: {color: a}
