# expect: 13:3 missing-barrier
version: 1
strict_barriers: true
resources:
  a: {type: texture, format: rgba16f}
  b: {type: texture, format: rgba16f}
passes:
  generate:
    kind: compute
    compute: write_image.comp
    images: {u_out: {image: a, access: write}}
    dispatch: {over: a}
  copy:
    kind: compute
    compute: copy_image.comp
    images:
      u_in: {image: a, access: read}
      u_out: {image: b, access: write}
    dispatch: {over: b}
outputs: {color: b}
