description: "IBL prefilter samples x roughness levels x BRDF LUT vs analytic fit, against a Monte-Carlo integral of the environment with the exact BRDF (no lights: the IBL term alone; a small bright sun tests filtered importance sampling)"
pipeline: ibl
scene: scenes/sky_only.yaml   # beside this file
size: 1920x1080
sweeps: {ibl.samples: [16, 64, 256, 1024], ibl.levels: [4, 6, 9], ibl.brdf: [lut, analytic]}
references: [oracle-ibl]
passes: [ibl_irradiance, ibl_prefilter, ibl_brdf_lut, composition]
