# expect: 13:16 sampler-compare
version: 1
resources:
  src: {type: texture, format: rgba8}
  depth: {type: texture, format: depth32f}
  out: {type: texture, format: rgba8}
passes:
  make: {kind: fullscreen, fragment: fill.frag, color: [{target: src}], depth: {target: depth, load: clear, test: false, write: true}}
  show:
    kind: fullscreen
    fragment: plain_depth.frag
    samplers:
      u_depth: {texture: depth, compare: less_equal}
    color: [{target: out}]
outputs: {color: out}
