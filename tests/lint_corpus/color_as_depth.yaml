# expect: 11:21 color-as-depth
version: 1
resources:
  out: {type: texture, format: rgba8}
  z: {type: texture, format: r32f}
passes:
  draw:
    kind: raster
    vertex: gbuffer.vert
    color: [{target: out}]
    depth: {target: z}
outputs: {color: out}
