# expect: 11:15 bad-enum
version: 1
resources:
  out: {type: texture, format: rgba8}
passes:
  fill:
    kind: fullscreen
    fragment: fill.frag
    color:
      - target: out
        load: keep
outputs: {color: out}
