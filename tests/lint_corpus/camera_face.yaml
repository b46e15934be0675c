# expect: 10:35 bad-value
# args: --scene mirror
version: 1
resources:
  shadow: {type: texture, format: depth32f, size: [256, 256]}
  out: {type: texture, format: rgba8}
passes:
  from_sun:
    kind: raster
    camera: {light: light2, face: 3}
    vertex: ../../shaders/depth_prepass.vert
    depth: {target: shadow}
  show:
    kind: fullscreen
    fragment: blit.frag
    samplers: {u_src: shadow}
    color: [{target: out}]
outputs: {color: out}
