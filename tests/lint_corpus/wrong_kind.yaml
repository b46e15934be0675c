# expect: 8:11 wrong-kind
version: 1
resources:
  out: {type: texture, format: rgba16f}
passes:
  # kind: fullscreen changed to compute, and nothing else: one finding at the kind, not four
  fill:
    kind: compute
    fragment: fill.frag
    color: [{target: out}]
outputs: {color: out}
