# expect: 10:15 bad-viewport
version: 1
resources:
  atlas: {type: texture, format: depth32f, size: [512, 256]}
  out: {type: texture, format: rgba8}
passes:
  slice:
    kind: raster
    vertex: ../../shaders/depth_prepass.vert
    viewport: [256, 0, 512, 256]
    depth: {target: atlas}
  show:
    kind: fullscreen
    fragment: blit.frag
    samplers: {u_src: atlas}
    color: [{target: out}]
outputs: {color: out}
