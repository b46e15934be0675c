# expect: 10:21 image-format
version: 1
resources:
  depth: {type: texture, format: depth24}
  out: {type: texture, format: rgba16f}
passes:
  generate:
    kind: compute
    compute: write_image.comp
    images: {u_out: {image: depth, access: write}}
    dispatch: {over: out}
outputs: {color: out}
