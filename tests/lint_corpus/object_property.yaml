# expect: 12:32 object-property
# args: --scene corner
version: 1
resources:
  out: {type: texture, format: rgba8}
  depth: {type: texture, format: depth32f}
passes:
  tinted:
    kind: raster
    vertex: ../../shaders/gbuffer.vert
    fragment: fill.frag
    draw: {uniforms: {u_tint: "${object.tint}"}}
    color: [{target: out}]
    depth: {target: depth}
outputs: {color: out}
