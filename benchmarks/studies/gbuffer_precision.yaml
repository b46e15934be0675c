description: G-buffer precision (position from the depth buffer or a target; normal formats) and its effect on AO and SSR
pipeline: full
scene: mirror
size: 1920x1080
sweeps: {gbuffer.position_format: [depth, r32f, rgba16f, rgba32f], gbuffer.normal_format: [rgba16f, rgba32f]}
references: [oracle-ao, oracle-reflection]
passes: [depth_prepass, gbuffer_lambert, gbuffer_pbr]
