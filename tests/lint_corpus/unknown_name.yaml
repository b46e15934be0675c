# expect: 10:12 unknown-name
version: 1
params:
  fill.enabled: {type: bool, default: true}
resources:
  out: {type: texture, format: rgba8}
passes:
  fill:
    kind: fullscreen
    when: "fill.enbled and scene.lights > 0"
    fragment: fill.frag
    color: [{target: out}]
outputs: {color: out}
