# expect: 9:64 optional-image
version: 1
resources:
  out: {type: texture, format: rgba16f}
passes:
  generate:
    kind: compute
    compute: write_image.comp
    images: {u_out: {image: out, access: read_write, optional: true}}
    dispatch: {over: out}
outputs: {color: out}
