# Known bug 2, the other compare ops: a pre-pass pipeline whose G-buffer tests not_equal / greater_equal.
# fuzz(0): render {input} default -o out.exr --size 16x16
# fuzz(0): render {input} corner -o out.exr --size 16x16 --aov all
# fuzz(0,1): lint {input}
version: 1
extends: pbr_prepass
name: p02_depth_compare_others
passes:
  gbuffer_lambert:
    depth: {target: depth, load: load, compare: not_equal, write: false}
  gbuffer_pbr:
    depth: {target: depth, load: load, compare: greater_equal, write: false}
