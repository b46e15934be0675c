description: TAA's frames of accumulation and neighbourhood clamp against a 16x supersampled render of the aliased base (error vs frames, cost per frame)
pipeline: taa
scene: default
size: 480x270
reference_pipeline: deferred
supersample: 4
sweeps: {frames: [1, 2, 4, 8, 16, 32], taa.clamp: [true, false]}
references: [config]
passes: [taa_resolve]
warmup: 8
frames: 32
