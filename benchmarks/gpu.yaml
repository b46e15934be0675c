# Every GPU number in the README and docs/performance.md, in one command on a machine with a GPU:
#   rgraph bench --suite benchmarks/gpu.yaml --json results.json --markdown results.md
description: rgraph GPU benchmarks (issues 3-6)
frames: 100
warmup: 10
runs:
  - {name: deferred_default, pipeline: deferred, scene: default, size: 1920x1080}
  - {name: pbr_spheres, pipeline: pbr, scene: pbr_spheres, size: 1920x1080}
  - {name: overdraw_no_prepass, pipeline: deferred, scene: overdraw, size: 1920x1080}
  - {name: overdraw_prepass, pipeline: deferred_prepass, scene: overdraw, size: 1920x1080}
  - {name: ssao_fragment_full, pipeline: ssao, scene: default, size: 1920x1080}
  - {name: ssao_compute_full, pipeline: ssao_compute, scene: default, size: 1920x1080}
  - {name: ssao_fragment_half, pipeline: ssao, scene: default, size: 1920x1080, set: [ssao.scale=0.5]}
  - {name: ssao_compute_half, pipeline: ssao_compute, scene: default, size: 1920x1080, set: [ssao.scale=0.5]}
  - {name: ssao_fragment_full_4k, pipeline: ssao, scene: default, size: 3840x2160}
  - {name: ssao_compute_full_4k, pipeline: ssao_compute, scene: default, size: 3840x2160}
  - {name: ssao_fragment_half_4k, pipeline: ssao, scene: default, size: 3840x2160, set: [ssao.scale=0.5]}
  - {name: ssao_compute_half_4k, pipeline: ssao_compute, scene: default, size: 3840x2160, set: [ssao.scale=0.5]}
