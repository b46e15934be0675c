# A valid pipeline whose plan the tests assert: order, culling, barriers, aliasing.
version: 1
params:
  blur.enabled: {type: bool, default: true}
resources:
  a: {type: texture, format: rgba16f}
  b: {type: texture, format: rgba16f}
  c: {type: texture, format: rgba16f}
  d: {type: texture, format: rgba16f}
  out: {type: texture, format: rgba8}
  scratch: {type: texture, format: rgba8}
passes:
  show:                      # declared first, runs last: it reads d
    kind: fullscreen
    fragment: blit.frag
    samplers: {u_src: d}
    color: [{target: out}]
  generate:
    kind: compute
    compute: write_image.comp
    images: {u_out: {image: a, access: write}}
    dispatch: {over: a, local_size: [16, 8]}
  copy:
    kind: compute
    compute: copy_image.comp
    images:
      u_in: {image: a, access: read}
      u_out: {image: b, access: write}
    dispatch: {over: b}
  blur:
    kind: fullscreen
    fragment: blit.frag
    samplers: {u_src: b}
    color: [{target: c}]
  blur2:
    kind: fullscreen
    when: blur.enabled
    fragment: blit.frag
    samplers: {u_src: c}
    color: [{target: d}]
  dead:
    kind: fullscreen
    fragment: fill.frag
    color: [{target: scratch}]
outputs:
  color: out
  aovs:
    scratch: {texture: scratch, select: rgb}
