# expect: 12:14 integer-filter
version: 1
resources:
  ids: {type: texture, format: r8ui}
  out: {type: texture, format: rgba8}
passes:
  ids: {kind: fullscreen, fragment: fill.frag, color: [{target: ids}]}
  show:
    kind: fullscreen
    fragment: usample.frag
    samplers:
      u_src: {texture: ids, filter: linear}
    color: [{target: out}]
outputs: {color: out}
