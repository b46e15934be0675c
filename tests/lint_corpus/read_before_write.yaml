# expect: 11:14 read-before-write
version: 1
resources:
  src: {type: texture, format: rgba8}
  out: {type: texture, format: rgba8}
passes:
  blit:
    kind: fullscreen
    fragment: blit.frag
    samplers:
      u_src: src
    color: [{target: out}]
outputs: {color: out}
