# expect: 11:35 wrong-type
version: 1
resources:
  out: {type: texture, format: rgba8}
  depth: {type: texture, format: depth24}
passes:
  draw:
    kind: raster
    vertex: gbuffer.vert
    color: [{target: out}]
    depth: {target: depth, clear: far}
outputs: {color: out}
