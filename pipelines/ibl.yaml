# Deferred PBR with image-based lighting from the scene's environment (split sum: SH irradiance,
# GGX-prefiltered environment, BRDF LUT, each built once per plan) and shadow maps for the lights that
# cast them. Without an environment (and shadow-casting lights) it is exactly pbr.yaml.
version: 1
extends: pbr.yaml
include: [fragments/shadows.yaml, fragments/ibl.yaml]
name: ibl
description: "pbr + image-based lighting (split sum, once per plan) + shadow maps."
