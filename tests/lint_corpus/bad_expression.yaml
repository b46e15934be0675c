# expect: 8:25 bad-expression
version: 1
resources:
  out: {type: texture, format: rgba8}
passes:
  fill:
    kind: fullscreen
    when: scene.lights >
    fragment: fill.frag
    color: [{target: out}]
outputs: {color: out}
