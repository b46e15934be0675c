# expect: 7:11 bad-enum
version: 1
resources:
  out: {type: texture, format: rgba8}
passes:
  fill:
    kind: rastr
    fragment: fill.frag
    color: [{target: out}]
outputs: {color: out}
