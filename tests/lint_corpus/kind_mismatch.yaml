# expect: 10:23 kind-mismatch
version: 1
resources:
  frame: {type: buffer, generator: frame}
  out: {type: texture, format: rgba8}
passes:
  blit:
    kind: fullscreen
    fragment: blit.frag
    samplers: {u_src: frame}
    color: [{target: out}]
outputs: {color: out}
