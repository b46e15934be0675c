# Fragment (include it; not a pipeline on its own): the practice's depth pre-pass.
# A depth-only pass (vertex stage, no fragment stage) clears and writes depth with LESS_OR_EQUAL;
# the Lambert G-buffer pass then LOADS that depth (no clear), tests LESS_OR_EQUAL and writes nothing.
passes:
  depth_prepass:
    kind: raster
    description: Depth only, no fragment shader; the G-buffer passes test against it.
    vertex: depth_prepass.vert
    draw: scene
    buffers: {Frame: frame}
    depth: {target: depth, load: clear, clear: 1.0, test: true, compare: less_equal, write: true}
    cull: back
  gbuffer_lambert:
    depth: {target: depth, load: load, test: true, compare: less_equal, write: false}
