# Scene-driven culling: the effect pass runs only for reflective scenes; its consumer adapts.
version: 1
resources:
  base: {type: texture, format: rgba16f}
  effect: {type: texture, format: rgba16f}
  out: {type: texture, format: rgba16f}
passes:
  base:
    kind: fullscreen
    fragment: fill.frag
    color: [{target: base}]
  effect:
    kind: fullscreen
    when: scene.reflective > 0
    fragment: fill.frag
    color: [{target: effect}]
  combine:
    kind: fullscreen
    fragment: two_samplers.frag
    samplers:
      u_a: base
      u_b: {texture: effect, optional: true}
    color: [{target: out}]
  overlay:
    kind: fullscreen
    when: scene.reflective > 0
    fragment: fill.frag
    color: [{target: out, load: load}]
  tint:
    kind: fullscreen
    fragment: fill.frag
    color: [{target: out, load: load}]
outputs: {color: out}
