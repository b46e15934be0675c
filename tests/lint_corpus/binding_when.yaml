# expect: 12:34 unknown-name
version: 1
resources:
  a: {type: texture, format: rgba8}
  out: {type: texture, format: rgba8}
passes:
  fill: {kind: fullscreen, fragment: fill.frag, color: [{target: a}]}
  blit:
    kind: fullscreen
    fragment: blit.frag
    samplers:
      u_src: {texture: a, when: "scene.emisive > 0"}
    color: [{target: out}]
outputs: {color: out}
