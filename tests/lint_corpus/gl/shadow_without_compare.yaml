# expect: 13:17 sampler-compare
version: 1
resources:
  src: {type: texture, format: rgba8}
  depth: {type: texture, format: depth32f}
  out: {type: texture, format: rgba8}
passes:
  make: {kind: fullscreen, fragment: fill.frag, color: [{target: src}], depth: {target: depth, load: clear, test: false, write: true}}
  show:
    kind: fullscreen
    fragment: shadow.frag
    samplers:
      u_shadow: {texture: depth}
    color: [{target: out}]
outputs: {color: out}
