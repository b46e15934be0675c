# expect: 5:3 duplicate-key
version: 1
resources:
  out: {type: texture, format: rgba8}
  out: {type: texture, format: rgba16f}
passes: {}
outputs: {color: out}
