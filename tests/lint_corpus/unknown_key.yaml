# expect: 5:1 unknown-key
version: 1
resources:
  out: {type: texture, format: rgba8}
pases:
  fill: {kind: fullscreen, fragment: fill.frag, color: [{target: out}]}
outputs: {color: out}
