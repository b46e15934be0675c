# expect: 15:15 unknown-resource
version: 1
params:
  src: {type: enum, choices: [a, b], default: b}
resources:
  a: {type: texture, format: rgba8}
  out: {type: texture, format: rgba8}
passes:
  fill: {kind: fullscreen, fragment: fill.frag, color: [{target: a}]}
  blit:
    kind: fullscreen
    fragment: blit.frag
    samplers:
      # the parameter picks a texture the pipeline does not declare
      u_src: "${'a' if src == 'a' else 'c'}"
    color: [{target: out}]
outputs: {color: out}
