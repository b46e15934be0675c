# Experiments: what each G-buffer render target costs (mirror scene, both G-buffer passes after the
# pre-pass; later targets dropped as unread), and the full pipeline at 4K for reference.
#   rgraph bench --suite benchmarks/experiments_gbuffer_layout.yaml --json r.json --markdown r.md
description: G-buffer layout experiments
frames: 100
warmup: 10
runs:
  - {name: upto_position_4k, pipeline: benchmarks/experiments/gbuffer_upto_position.yaml, scene: mirror, size: 3840x2160}
  - {name: upto_normal_4k, pipeline: benchmarks/experiments/gbuffer_upto_normal.yaml, scene: mirror, size: 3840x2160}
  - {name: upto_albedo_4k, pipeline: benchmarks/experiments/gbuffer_upto_albedo.yaml, scene: mirror, size: 3840x2160}
  - {name: upto_material_4k, pipeline: benchmarks/experiments/gbuffer_upto_material.yaml, scene: mirror, size: 3840x2160}
  - {name: upto_reflect_4k, pipeline: benchmarks/experiments/gbuffer_upto_reflect.yaml, scene: mirror, size: 3840x2160}
  - {name: upto_reflect_normal_rg16f_4k, pipeline: benchmarks/experiments/gbuffer_upto_reflect_normal_rg16f.yaml, scene: mirror, size: 3840x2160}
  - {name: upto_position_rgba16f_4k, pipeline: benchmarks/experiments/gbuffer_upto_position.yaml, scene: mirror, size: 3840x2160, set: [gbuffer.position_format=rgba16f]}
  - {name: full_mirror_4k, pipeline: full, scene: mirror, size: 3840x2160}
  - {name: full_default_4k, pipeline: full, scene: default, size: 3840x2160}
  - {name: full_mirror, pipeline: full, scene: mirror, size: 1920x1080}
