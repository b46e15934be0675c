# expect: 16:15 redundant-barrier
version: 1
resources:
  img: {type: texture, format: rgba16f}
  out: {type: texture, format: rgba8}
passes:
  generate:
    kind: compute
    compute: write_image.comp
    images: {u_out: {image: img, access: write}}
    dispatch: {over: img}
  show:
    kind: fullscreen
    fragment: blit.frag
    samplers: {u_src: img}
    barriers: [texture_fetch, shader_storage]
    color: [{target: out}]
outputs: {color: out}
