# A small suite CI runs on llvmpipe to catch relative regressions (tests/test_bench_regressions.py).
description: small llvmpipe suite
frames: 3
warmup: 1
runs:
  - {name: ssao_fragment, pipeline: ssao, scene: corner, size: 160x120}
  - {name: ssao_compute, pipeline: ssao_compute, scene: corner, size: 160x120}
