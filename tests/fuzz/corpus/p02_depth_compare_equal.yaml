# Known bug 2: `compare: equal` in a raster pass's depth state; `render` crashed on it.
# fuzz(0): render {input} default -o out.exr --size 16x16
# fuzz(0): plan {input} --scene default
# fuzz(0,1): lint {input}
version: 1
extends: deferred
name: p02_depth_compare_equal
passes:
  gbuffer_lambert:
    depth: {target: depth, load: clear, clear: 1.0, compare: equal, write: true}
