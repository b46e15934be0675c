# expect: 10:23 feedback-loop
version: 1
resources:
  out: {type: texture, format: rgba8}
passes:
  fill: {kind: fullscreen, fragment: fill.frag, color: [{target: out}]}
  blur:
    kind: fullscreen
    fragment: blit.frag
    samplers: {u_src: out}
    color: [{target: out, load: load}]
outputs: {color: out}
