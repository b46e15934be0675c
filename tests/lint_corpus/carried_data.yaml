# expect: 5:12 invalid-value
version: 1
resources:
  img: {type: texture, format: rgba16f}
  weights: {type: buffer, data: [1, 2, 3, 4], carried: true}
passes:
  generate:
    kind: compute
    compute: write_image.comp
    buffers: {Weights: weights}
    images: {u_out: {image: img, access: write}}
    dispatch: {over: img}
outputs: {color: img}
