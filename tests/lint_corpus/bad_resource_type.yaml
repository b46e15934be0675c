# expect: 4:15 bad-enum
version: 1
resources:
  out: {type: txture, format: rgba8}
outputs: {color: out}
