description: "Fresnel: spherical-Gaussian fit vs Schlick power 5, against the float64 BRDF with the exact power"
pipeline: pbr
scene: pbr_spheres
size: 1920x1080
sweeps: {pbr.fresnel: [spherical_gaussian, schlick_pow5]}
set: [hdr_format=rgba32f, gbuffer.normal_format=rgba32f]
references: [brdf]
passes: [composition]
