# expect: 10:31 aov-components
version: 1
resources:
  ao: {type: texture, format: r16f}
passes:
  fill: {kind: fullscreen, fragment: fill.frag, color: [{target: ao}]}
outputs:
  color: ao
  aovs:
    ao: {texture: ao, select: rgb}
