description: TAA's blend weight and neighbourhood clamp, converged (after the timed frames), against a 16x supersampled render of the aliased base
pipeline: taa
scene: default
size: 480x270
reference_pipeline: deferred
supersample: 4
sweeps: {taa.alpha: [0.25, 0.125, 0.0625, 0.03125], taa.clamp: [true, false]}
references: [config]
passes: [taa_resolve]
warmup: 16
frames: 32
