# expect: 9:3 unset-uniform, 9:3 unset-uniform
version: 1
resources:
  src: {type: texture, format: rgba8}
  depth: {type: texture, format: depth32f}
  out: {type: texture, format: rgba8}
passes:
  make: {kind: fullscreen, fragment: fill.frag, color: [{target: src}], depth: {target: depth, load: clear, test: false, write: true}}
  show:
    kind: fullscreen
    fragment: frame_blit.frag
    samplers: {u_src: src}
    color: [{target: out}]
outputs: {color: out}
