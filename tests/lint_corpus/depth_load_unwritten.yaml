# expect: 11:21 depth-load-unwritten
version: 1
resources:
  out: {type: texture, format: rgba8}
  depth: {type: texture, format: depth24}
passes:
  draw:
    kind: raster
    vertex: gbuffer.vert
    color: [{target: out}]
    depth: {target: depth, load: load, compare: less_equal, write: false}
outputs: {color: out}
