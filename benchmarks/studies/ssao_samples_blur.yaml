description: SSAO samples x blur size, against SSAO at 128 samples (variance) and converged ray-traced AO (total error)
pipeline: ssao_compute
scene: cornell
size: 1920x1080
sweeps: {ssao.samples: [8, 16, 32, 64, 128], ssao.blur_size: [1, 2, 4]}
references: [config, oracle-ao]
reference_set: [ssao.samples=128, ssao.blur_size=4]
metric_aov: ao
passes: [ssao, ssao_blur]
