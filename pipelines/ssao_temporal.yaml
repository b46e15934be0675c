# SSAO accumulated over frames instead of blurred: each frame a pixel takes the next rotation of the noise
# tile (SSAO_TEMPORAL, from the Frame's index), and a history (ao_temporal, last frame's read as
# ao_temporal@prev) keeps their running mean. A second user of history after TAA; still cameras only
# (no reprojection). Noise against frames: docs/temporal.md.
#   rgraph render ssao_temporal default --frames 16 -o ao.exr --aov ao_temporal
version: 1
extends: ssao_compute.yaml
name: ssao_temporal
description: ssao_compute with the box blur replaced by a temporal accumulation of rotated noise.

params:
  ssao.temporal_alpha: {type: float, default: 0.0625, min: 0.001, max: 1.0,
                        description: "weight of each new frame once converged (1 / (frame + 1) before: an exact mean)"}

resources:
  ao_temporal: {type: texture, format: r32f, scale: "${ssao.scale}", history: true,
                description: "the accumulated AO; last frame's is ao_temporal@prev"}

passes:
  ssao:
    defines: {SSAO_TEMPORAL: 1}
  ao_accumulate:
    kind: compute
    description: this frame's raw AO into the running mean
    when: ssao.enabled and scene.occluders > 0
    compute: ao_accumulate.comp
    buffers: {Frame: frame}
    samplers:
      u_ao_raw: {texture: ao_raw, filter: nearest, local: true}
      u_history: {texture: ao_temporal@prev, filter: nearest}
    uniforms: {u_alpha: "${ssao.temporal_alpha}"}
    images: {u_out: {image: ao_temporal, access: write}}
    dispatch: {over: ao_temporal}
  composition:
    samplers:
      u_ao: {texture: ao_temporal, optional: true, filter: nearest}

outputs:
  aovs:
    ao_temporal: {texture: ao_temporal, select: r, default: 1.0, description: "the accumulated AO (at the AO's resolution)"}
