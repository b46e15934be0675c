# expect: 4:32 bad-enum
version: 1
resources:
  out: {type: texture, format: rgb8}
passes:
  fill: {kind: fullscreen, fragment: fill.frag, color: [{target: out}]}
outputs: {color: out}
