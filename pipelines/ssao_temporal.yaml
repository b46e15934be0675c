# SSAO accumulated over frames instead of blurred (ssao_compute with ssao.filter: temporal): each frame a
# pixel takes the next rotation of the noise tile (and, with ssao.slices, the next strided slice
# of the kernel), and a reprojected history (ao_history, last frame's read as ao_history@prev) keeps their
# running mean; a moving camera keeps what the surface had, a revealed surface starts from the blurred
# raw AO. Noise against frames: docs/temporal.md.
#   rgraph render ssao_temporal default --frames 16 -o ao.exr --aov ao_temporal
version: 1
extends: ssao_compute.yaml
name: ssao_temporal
description: ssao_compute with the box blur replaced by a reprojected temporal accumulation of rotated noise.

params:
  ssao.filter: {default: temporal}

outputs:
  aovs:
    ao_temporal: {texture: ao, select: r, default: 1.0, description: "the accumulated AO (at the AO's resolution)"}
