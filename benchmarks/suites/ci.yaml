# A small llvmpipe suite, for relative regressions between two commits on one machine: rgraph bench --suite ci
description: small llvmpipe suite
frames: 3
warmup: 1
runs:
  - {name: ssao_fragment, pipeline: ssao, scene: corner, size: 160x120}
  - {name: ssao_compute, pipeline: ssao_compute, scene: corner, size: 160x120}
