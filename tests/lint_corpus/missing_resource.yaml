# expect: 11:23 unknown-resource
version: 1
resources:
  src: {type: texture, format: rgba8}
  out: {type: texture, format: rgba8}
passes:
  fill: {kind: fullscreen, fragment: fill.frag, color: [{target: src}]}
  blit:
    kind: fullscreen
    fragment: blit.frag
    samplers: {u_src: scr}
    color: [{target: out}]
outputs: {color: out}
