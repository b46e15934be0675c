# expect: 10:8 aov-channels, 11:48 aov-channels
version: 1
resources:
  lit: {type: texture, format: rgba16f}
passes:
  fill: {kind: fullscreen, fragment: fill.frag, color: [{target: lit}]}
outputs:
  color: lit
  aovs:
    R: {texture: lit, select: r}
    lit: {texture: lit, select: rgb, channels: [R, G, G]}
