# expect: 9:21 repeat-group
version: 1
resources:
  a: {type: texture, format: rgba8}
  b: {type: texture, format: rgba8}
passes:
  first:
    kind: fullscreen
    repeat: {count: 2, group: blur}
    fragment: fill.frag
    color: [{target: a}]
  second:
    kind: fullscreen
    repeat: {count: 3, group: blur}
    fragment: blit.frag
    samplers: {u_src: a}
    color: [{target: b}]
outputs: {color: b}
