# expect: 10:22 store-discarded
version: 1
resources:
  tmp: {type: texture, format: rgba8}
  out: {type: texture, format: rgba8}
passes:
  fill:
    kind: fullscreen
    fragment: fill.frag
    color: [{target: tmp, store: dont_care}]
  blit:
    kind: fullscreen
    fragment: blit.frag
    samplers: {u_src: tmp}
    color: [{target: out}]
outputs: {color: out}
