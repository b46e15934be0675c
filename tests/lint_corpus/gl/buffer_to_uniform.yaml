# expect: 14:23 buffer-to-uniform, 10:3 unset-uniform
version: 1
resources:
  src: {type: texture, format: rgba8}
  depth: {type: texture, format: depth32f}
  out: {type: texture, format: rgba8}
  kernel: {type: buffer, generator: ssao_kernel, count: 4, seed: 1}
passes:
  make: {kind: fullscreen, fragment: fill.frag, color: [{target: src}], depth: {target: depth, load: clear, test: false, write: true}}
  show:
    kind: fullscreen
    fragment: frame_blit.frag
    samplers: {u_src: src}
    buffers: {u_taps: kernel}
    uniforms: {u_gain: 1.0}
    color: [{target: out}]
outputs: {color: out}
