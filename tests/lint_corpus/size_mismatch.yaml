# expect: 12:18 size-mismatch
version: 1
resources:
  full: {type: texture, format: rgba8}
  half: {type: texture, format: rgba8, scale: 0.5}
passes:
  fill:
    kind: fullscreen
    fragment: fill.frag
    color:
      - {target: full}
      - {target: half}
outputs: {color: full}
