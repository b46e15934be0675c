# Known bug 8 with compute passes: the reader of the cycle first, the cycle through image stores.
# fuzz-file: copy.frag
# fuzz(1): lint {input}
# fuzz(2): plan {input}
version: 1
name: p08_cycle_reader_first_compute
resources:
  x: {type: texture, format: r16f}
  y: {type: texture, format: r16f}
  out: {type: texture, format: rgba16f}
passes:
  final:
    kind: fullscreen
    fragment: copy.frag
    samplers: {u_in: x}
    color: [{target: out}]
  b:
    kind: compute
    compute: ssao_blur.comp
    samplers: {u_ao_raw: y}
    images: {u_out: {image: x, access: write}}
    dispatch: {over: x}
  c:
    kind: compute
    compute: ssao_blur.comp
    samplers: {u_ao_raw: x}
    images: {u_out: {image: y, access: write}}
    dispatch: {over: y}
outputs: {color: out}
