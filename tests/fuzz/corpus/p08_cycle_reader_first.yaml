# Known bug 8: a cycle whose downstream reader is declared first (final samples x and writes out; b samples y,
# writes x; c samples x, writes y): a KeyError instead of the cycle.
# fuzz-file: copy.frag
# fuzz(1): lint {input}
# fuzz(2): plan {input}
# fuzz(2): render {input} default -o out.exr --size 16x16
version: 1
name: p08_cycle_reader_first
resources:
  x: {type: texture, format: rgba16f}
  y: {type: texture, format: rgba16f}
  out: {type: texture, format: rgba16f}
passes:
  final:
    kind: fullscreen
    fragment: copy.frag
    samplers: {u_in: x}
    color: [{target: out}]
  b:
    kind: fullscreen
    fragment: copy.frag
    samplers: {u_in: y}
    color: [{target: x}]
  c:
    kind: fullscreen
    fragment: copy.frag
    samplers: {u_in: x}
    color: [{target: y}]
outputs: {color: out}
