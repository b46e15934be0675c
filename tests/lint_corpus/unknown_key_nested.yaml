# expect: 10:23 unknown-key
version: 1
resources:
  out: {type: texture, format: rgba8}
passes:
  fill:
    kind: fullscreen
    fragment: fill.frag
    color:
      - {target: out, lod: clear}
outputs: {color: out}
