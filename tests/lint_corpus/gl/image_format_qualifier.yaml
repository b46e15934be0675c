# expect: 9:21 image-format
version: 1
resources:
  out: {type: texture, format: rgba16f}
passes:
  p:
    kind: compute
    compute: write_rgba32f.comp
    images: {u_out: {image: out, access: write}}
    dispatch: {over: out}
outputs: {color: out}
