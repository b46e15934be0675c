# expect: 4:45 bad-size
version: 1
resources:
  out: {type: texture, format: rgba8, size: [0, 100]}
passes:
  fill: {kind: fullscreen, fragment: fill.frag, color: [{target: out}]}
outputs: {color: out}
