# expect: 13:24 uniform-type, 13:43 uniform-type
version: 1
resources:
  src: {type: texture, format: rgba8}
  depth: {type: texture, format: depth32f}
  out: {type: texture, format: rgba8}
passes:
  make: {kind: fullscreen, fragment: fill.frag, color: [{target: src}], depth: {target: depth, load: clear, test: false, write: true}}
  show:
    kind: fullscreen
    fragment: frame_blit.frag
    samplers: {u_src: src}
    uniforms: {u_gain: [1, 2, 3], u_taps: [0, 0, 0, 1, 1, 1, 2, 2]}
    color: [{target: out}]
outputs: {color: out}
