# expect: 3:9 unknown-attribute
version: 1
resources:
  src: {type: texture, format: rgba8}
  depth: {type: texture, format: depth32f}
  out: {type: texture, format: rgba8}
passes:
  make: {kind: fullscreen, fragment: fill.frag, color: [{target: src}], depth: {target: depth, load: clear, test: false, write: true}}
  geo:
    kind: raster
    vertex: custom_attr.vert
    depth: {target: depth, load: load, test: true, write: true}
  show: {kind: fullscreen, fragment: plain_depth.frag, samplers: {u_depth: depth}, color: [{target: out}]}
outputs: {color: out}
