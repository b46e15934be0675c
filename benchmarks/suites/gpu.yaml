# Every GPU number in the README and docs/performance.md, in one command on a machine with a GPU:
#   rgraph bench --suite gpu --json results.json --markdown results.md
description: rgraph GPU benchmarks
frames: 100
warmup: 10
runs:
  # issue 3-5: base pipelines, PBR, pre-pass
  - {name: deferred_default, pipeline: deferred, scene: default, size: 1920x1080}
  - {name: pbr_spheres, pipeline: pbr, scene: pbr_spheres, size: 1920x1080}
  - {name: overdraw_no_prepass, pipeline: deferred, scene: overdraw, size: 1920x1080}
  - {name: overdraw_prepass, pipeline: deferred_prepass, scene: overdraw, size: 1920x1080}
  # issue 6: SSAO fragment vs compute, full vs half resolution, 1080p and 4K
  - {name: ssao_fragment_full, pipeline: ssao, scene: default, size: 1920x1080}
  - {name: ssao_compute_full, pipeline: ssao_compute, scene: default, size: 1920x1080}
  - {name: ssao_fragment_half, pipeline: ssao, scene: default, size: 1920x1080, set: [ssao.scale=0.5]}
  - {name: ssao_compute_half, pipeline: ssao_compute, scene: default, size: 1920x1080, set: [ssao.scale=0.5]}
  - {name: ssao_fragment_full_4k, pipeline: ssao, scene: default, size: 3840x2160}
  - {name: ssao_compute_full_4k, pipeline: ssao_compute, scene: default, size: 3840x2160}
  - {name: ssao_fragment_half_4k, pipeline: ssao, scene: default, size: 3840x2160, set: [ssao.scale=0.5]}
  - {name: ssao_compute_half_4k, pipeline: ssao_compute, scene: default, size: 3840x2160, set: [ssao.scale=0.5]}
  # issue 7: DSSAO vs SSAO on the Cornell box
  - {name: cornell_ssao_fragment, pipeline: ssao, scene: cornell, size: 1920x1080}
  - {name: cornell_ssao_compute, pipeline: ssao_compute, scene: cornell, size: 1920x1080}
  - {name: cornell_dssao_fragment, pipeline: dssao, scene: cornell, size: 1920x1080}
  - {name: cornell_dssao_compute, pipeline: dssao_compute, scene: cornell, size: 1920x1080}
  # issue 8: SSR per step count, fragment and compute
  - {name: ssr_fragment_16, pipeline: ssr, scene: mirror, size: 1920x1080, set: [ssr.steps=16]}
  - {name: ssr_fragment_32, pipeline: ssr, scene: mirror, size: 1920x1080, set: [ssr.steps=32]}
  - {name: ssr_fragment_64, pipeline: ssr, scene: mirror, size: 1920x1080, set: [ssr.steps=64]}
  - {name: ssr_fragment_128, pipeline: ssr, scene: mirror, size: 1920x1080, set: [ssr.steps=128]}
  - {name: ssr_compute_16, pipeline: ssr_compute, scene: mirror, size: 1920x1080, set: [ssr.steps=16]}
  - {name: ssr_compute_32, pipeline: ssr_compute, scene: mirror, size: 1920x1080, set: [ssr.steps=32]}
  - {name: ssr_compute_64, pipeline: ssr_compute, scene: mirror, size: 1920x1080, set: [ssr.steps=64]}
  - {name: ssr_compute_128, pipeline: ssr_compute, scene: mirror, size: 1920x1080, set: [ssr.steps=128]}
  # issue 10: the full pipeline, and CPU cost with many objects
  - {name: full_default, pipeline: full, scene: default, size: 1920x1080}
  - {name: full_mirror, pipeline: full, scene: mirror, size: 1920x1080}
  - {name: full_pbr_spheres, pipeline: full, scene: pbr_spheres, size: 1920x1080}
  - {name: full_mirror_4k, pipeline: full, scene: mirror, size: 3840x2160}
  - {name: full_many_objects_100, pipeline: full, scene: many_objects_100, size: 1920x1080}
  - {name: full_many_objects_1000, pipeline: full, scene: many_objects, size: 1920x1080}
  # G-buffer precision and its cost
  - {name: deferred_default_pos16, pipeline: deferred, scene: default, size: 1920x1080, set: [gbuffer.position_format=rgba16f]}
  - {name: full_default_4k, pipeline: full, scene: default, size: 3840x2160}
  - {name: full_default_4k_half_ao, pipeline: full, scene: default, size: 3840x2160, set: [ssao.scale=0.5]}
  - {name: full_mirror_4k_half_ao, pipeline: full, scene: mirror, size: 3840x2160, set: [ssao.scale=0.5]}
  - {name: full_default_half_ao, pipeline: full, scene: default, size: 1920x1080, set: [ssao.scale=0.5]}
  - {name: full_default_pos16, pipeline: full, scene: default, size: 1920x1080, set: [gbuffer.position_format=rgba16f]}
  # the position in a linear-depth target (cleared), the layout of before the depth buffer was read directly
  - {name: full_default_pos_r32f, pipeline: full, scene: default, size: 1920x1080, set: [gbuffer.position_format=r32f]}
  - {name: full_mirror_pos_r32f, pipeline: full, scene: mirror, size: 1920x1080, set: [gbuffer.position_format=r32f]}
  - {name: full_mirror_4k_pos_r32f, pipeline: full, scene: mirror, size: 3840x2160, set: [gbuffer.position_format=r32f]}
