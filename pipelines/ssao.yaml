# SSAO, as the practice describes it: an occlusion pass (global params, position + depth, normals,
# a 4x4 noise texture and a 64-sample kernel buffer -> one float channel), a box blur that reads
# only that target, and the composition multiplying the lighting by the blurred AO.
# It is the pre-pass PBR deferred pipeline plus two passes.
version: 1
extends: pbr_prepass.yaml
include: [fragments/ao_common.yaml]
name: ssao
description: pbr_prepass + SSAO (fragment passes) + box blur; composition multiplies the lighting by AO.

params:
  ssao.enabled: {type: bool, default: true, description: run SSAO at all (false gives the base image exactly)}
  ssao.scale: {type: float, default: 1.0, min: 0.25, max: 1.0, description: "AO resolution: 0.5 = half, with a depth-aware upsample"}
  ssao.filter:
    type: enum
    choices: [blur, temporal]
    default: blur
    description: "blur: the raw AO box-filtered; temporal: accumulated over frames, reprojected (the noise rotation and,
      with ssao.slices, the kernel's slice advance each frame; docs/temporal.md)"
  ssao.slices:
    type: int
    default: 1
    min: 1
    max: 8
    description: "the kernel taken in this many strided slices, one a frame: ssao.samples / slices samples a frame
      (with blur simply fewer samples; with temporal the frames add up to the whole kernel)"
  ssao.temporal_alpha: {type: float, default: 0.0625, min: 0.004, max: 1.0,
                        description: "temporal: weight of each new frame once converged (1 / frames before: an exact mean)"}

resources:
  ao_raw: {type: texture, format: r16f, scale: "${ssao.scale}"}
  ao: {type: texture, format: r16f, scale: "${ssao.scale}"}
  ao_full: {type: texture, format: r16f, description: AO upsampled to the output size (AOV only)}
  ao_raw_full: {type: texture, format: r16f, description: raw AO upsampled to the output size (AOV only)}
  ao_history: {type: texture, format: rg32ui, scale: "${ssao.scale}", history: true,
               description: "ssao.filter=temporal: the accumulated AO and its linear depth and frame count; last frame's is ao_history@prev"}

passes:
  ssao:
    kind: fullscreen
    description: Occlusion from a hemisphere kernel in view space; depth test off.
    when: ssao.enabled and scene.occluders > 0
    fragment: ssao.frag
    defines: &ssao_defines
      SSAO_SAMPLES: "${ssao.samples}"
      SSAO_RADIUS: "${float(ssao.radius)}"
      SSAO_BIAS: "${float(ssao.bias)}"
      AO_SCALE: "${float(ssao.scale)}"
      SSAO_TEMPORAL: "${ssao.filter == 'temporal'}"
      SSAO_SLICES: "${ssao.slices}"
    buffers: {Frame: frame, Kernel: ssao_kernel}
    samplers:
      u_position: "${'depth' if gbuffer.position_format == 'depth' else 'gbuf_position'}"
      u_normal: gbuf_normal
      u_noise: {texture: ssao_noise, filter: nearest, wrap: repeat}
    color: [{target: ao_raw, load: dont_care}]

  ssao_blur:
    kind: fullscreen
    description: Box filter over the raw AO only.
    when: "ssao.enabled and scene.occluders > 0 and ssao.filter == 'blur'"
    fragment: ssao_blur.frag
    defines: {AO_BLUR: "${ssao.blur_size}"}
    samplers: {u_ao_raw: {texture: ao_raw, filter: nearest}}
    color: [{target: ao, load: dont_care}]

  ao_accumulate:
    kind: fullscreen
    description: "ssao.filter=temporal, in place of the blur: this frame's raw AO into last frame's, reprojected"
    when: "ssao.enabled and scene.occluders > 0 and ssao.filter == 'temporal'"
    fragment: ao_accumulate.frag
    defines: {AO_SCALE: "${float(ssao.scale)}", AO_BLUR: "${ssao.blur_size}"}
    buffers: {Frame: frame}
    samplers:
      u_ao_raw: {texture: ao_raw, filter: nearest}
      u_position: "${'depth' if gbuffer.position_format == 'depth' else 'gbuf_position'}"
      u_history: {texture: ao_history@prev, filter: nearest}
    uniforms: {u_alpha: "${ssao.temporal_alpha}"}
    color: [{target: ao, load: dont_care}, {target: ao_history, load: dont_care}]

  composition:
    samplers:
      u_ao: {texture: ao, optional: true, filter: nearest}

  aov_ao:
    kind: fullscreen
    description: "AOV only, culled unless --aov ao: the blurred AO at the output size."
    fragment: aov_upsample.frag
    buffers: {Frame: frame}
    samplers: {u_src: {texture: ao, optional: true}, u_position: "${'depth' if gbuffer.position_format == 'depth' else 'gbuf_position'}"}
    color: [{target: ao_full, load: dont_care}]

  aov_ao_raw:
    kind: fullscreen
    description: "AOV only, culled unless --aov ao_raw: the raw AO at the output size."
    fragment: aov_upsample.frag
    buffers: {Frame: frame}
    samplers: {u_src: {texture: ao_raw, optional: true}, u_position: "${'depth' if gbuffer.position_format == 'depth' else 'gbuf_position'}"}
    color: [{target: ao_raw_full, load: dont_care}]

outputs:
  aovs:
    ao: {texture: ao_full, select: r, description: blurred AO (what the composition uses)}
    ao_raw: {texture: ao_raw_full, select: r, description: AO before the blur}
