# expect: 5:1 yaml-syntax
version: 1
resources:
  out: {type: texture, format: rgba8
