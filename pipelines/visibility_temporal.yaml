# `visibility` (the all-compute frame) with its SSAO accumulated over frames instead of blurred: each frame
# takes 8 of the kernel's 64 samples (a strided slice) at the next rotation of the noise tile, and a
# reprojected history (ssao.filter: temporal, pipelines/ssao_compute.yaml) adds them up. Converged, its AO
# is nearer the ray-traced reference than full's 64 blurred samples (benchmarks/studies/ssao_temporal.yaml:
# MAE 0.00580 against 0.00615 on `default`), for a quarter of their work a frame; a moved camera keeps what
# each surface had, a surface it reveals starts from the blurred raw AO. Numbers: docs/performance.md.
#   rgraph render visibility_temporal default --frames 64 -o out.exr
version: 1
extends: visibility.yaml
name: visibility_temporal
description: visibility with temporal SSAO (8 of 64 samples a frame, reprojected history) in place of the blur.

params:
  ssao.filter: {default: temporal}
  ssao.slices: {default: 8}
