# Experiments behind the G-buffer optimisation notes in docs/performance.md.
description: G-buffer cost experiments
frames: 100
warmup: 10
runs:
  - {name: gbuffer_5_targets, pipeline: deferred, scene: default, size: 1920x1080}
  - {name: gbuffer_1_target_rgba32f, pipeline: benchmarks/experiments/gbuffer_one_target.yaml, scene: default, size: 1920x1080, set: [gbuffer.position_format=rgba32f]}
  - {name: gbuffer_1_target_rgba16f, pipeline: benchmarks/experiments/gbuffer_one_target.yaml, scene: default, size: 1920x1080, set: [gbuffer.position_format=rgba16f]}
