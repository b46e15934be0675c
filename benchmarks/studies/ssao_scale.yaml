description: SSAO resolution scale (depth-aware upsample), against converged ray-traced AO
pipeline: ssao_compute
scene: cornell
size: 1920x1080
sweeps: {ssao.scale: [0.25, 0.5, 1.0]}
references: [oracle-ao]
passes: [ssao, ssao_blur, composition]
