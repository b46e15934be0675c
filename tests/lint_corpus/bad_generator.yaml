# expect: 4:37 bad-enum
version: 1
resources:
  kernel: {type: buffer, generator: ssao_kernal, count: 64}
  out: {type: texture, format: rgba8}
passes:
  fill: {kind: fullscreen, fragment: fill.frag, color: [{target: out}]}
outputs: {color: out}
