# expect: 8:3 unbound-sampler
version: 1
resources:
  a: {type: texture, format: rgba8}
  out: {type: texture, format: rgba8}
passes:
  fill: {kind: fullscreen, fragment: fill.frag, color: [{target: a}]}
  mix:
    kind: fullscreen
    fragment: two_samplers.frag
    samplers: {u_a: a}
    color: [{target: out}]
outputs: {color: out}
