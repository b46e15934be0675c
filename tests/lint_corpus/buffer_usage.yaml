# expect: 10:23 buffer-usage
version: 1
resources:
  params: {type: buffer, usage: uniform, size: 64}
  img: {type: texture, format: rgba16f}
passes:
  generate:
    kind: compute
    compute: write_image.comp
    buffers: {Params: {buffer: params, access: write}}
    images: {u_out: {image: img, access: write}}
    dispatch: {over: img}
outputs: {color: img}
