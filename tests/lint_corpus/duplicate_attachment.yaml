# expect: 11:18 duplicate-attachment
version: 1
resources:
  out: {type: texture, format: rgba8}
passes:
  fill:
    kind: fullscreen
    fragment: fill.frag
    color:
      - {target: out}
      - {target: out}
outputs: {color: out}
