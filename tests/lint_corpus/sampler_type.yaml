# expect: 11:23 sampler-type
version: 1
resources:
  ids: {type: texture, format: r8ui}
  out: {type: texture, format: rgba8}
passes:
  ids: {kind: fullscreen, fragment: uint_out.frag, color: [{target: ids}]}
  show:
    kind: fullscreen
    fragment: blit.frag
    samplers: {u_src: ids}
    color: [{target: out}]
outputs: {color: out}
