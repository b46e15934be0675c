description: SSAO blurred or accumulated over frames (reprojected), by the kernel's slices a frame, converged (after the timed frames), against converged ray-traced AO
pipeline: ssao_compute
scene: default
size: 480x270
sweeps: {ssao.filter: [blur, temporal], ssao.slices: [1, 2, 4, 8]}
references: [oracle-ao]
metric_aov: ao
passes: [ssao, ssao_blur, ao_accumulate]
warmup: 64
frames: 64
