description: SSAO as fragment vs compute passes (same algorithm), against converged ray-traced AO
pipeline: ssao_compute
scene: cornell
size: 1920x1080
sweeps: {pipeline: [ssao, ssao_compute], ssao.samples: [16, 64]}
references: [oracle-ao]
passes: [ssao, ssao_blur]
