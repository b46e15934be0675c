# expect: 11:40 invalid-value, 15:24 missing-key
version: 1
resources:
  out: {type: texture, format: rgba16f}
passes:
  # each mistake inside dispatch: at its value (they were all at `compute:`, whose name is pydantic's
  # tag for the compute-pass branch)
  generate:
    kind: compute
    compute: write_image.comp
    dispatch: {over: out, local_size: [0, 8]}
  again:
    kind: compute
    compute: write_image.comp
    dispatch: {groups: [4, 4]}
outputs: {color: out}
