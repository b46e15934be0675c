# rgraph batch batch.yaml --out out/batch [--workers N | --ray ADDRESS]   (rgraph examples batch copies this file out)
# 3 pipelines x 2 built-in scenes x an orbit of 4 views = 24 EXRs, each with G-buffer AOVs and (where the
# pipeline makes one) ambient occlusion; one line per job in out/batch/results.jsonl. See docs/distributed.md.
description: G-buffer and AO views around the default and corner scenes
size: 320x240
scenes: [default, corner]
cameras:
  - name: orbit
    orbit: {views: 4, target: [0, 0.5, 0], radius: 6.5, height: 2.2, start: 20}
groups:
  - pipelines: [deferred]
    aovs: [P, Z, N, albedo, material]
  - pipelines: [ssao]
    aovs: [P, Z, N, albedo, material, ao]
  - pipelines: [dssao]
    aovs: [P, Z, N, albedo, material, dssao_ao]
