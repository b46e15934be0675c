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

resources:
  ao_raw: {type: texture, format: r16f, scale: "${ssao.scale}"}
  ao: {type: texture, format: r16f, scale: "${ssao.scale}"}
  ao_full: {type: texture, format: r16f, description: AO upsampled to the output size (AOV only)}
  ao_raw_full: {type: texture, format: r16f, description: raw AO upsampled to the output size (AOV only)}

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
    buffers: {Frame: frame, Kernel: ssao_kernel}
    samplers:
      u_position: "${'depth' if gbuffer.position_format == 'depth' else 'gbuf_position'}"
      u_normal: gbuf_normal
      u_noise: {texture: ssao_noise, filter: nearest, wrap: repeat}
    color: [{target: ao_raw, load: dont_care}]

  ssao_blur:
    kind: fullscreen
    description: Box filter over the raw AO only.
    when: ssao.enabled and scene.occluders > 0
    fragment: ssao_blur.frag
    defines: {AO_BLUR: "${ssao.blur_size}"}
    samplers: {u_ao_raw: {texture: ao_raw, filter: nearest}}
    color: [{target: ao, load: dont_care}]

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
