# expect: 10:59 unwritten-attachment
version: 1
resources:
  out: {type: texture, format: rgba16f}
  extra: {type: texture, format: rgba16f}
passes:
  generate:
    kind: compute
    compute: declared_unstored.comp
    images: {u_out: {image: out, access: write}, u_extra: {image: extra, access: write}}
    dispatch: {over: out}
outputs: {color: out, aovs: {extra: {texture: extra, select: rgb}}}
