# DSSAO, the practice's extra credit: screen-space directional occlusion with one indirect bounce
# (Ritschel, Grosch & Seidel, "Approximating Dynamic Global Illumination in Image Space", I3D 2009),
# on the SSAO kernel, noise and box blur. Visibility is kept as 2-band spherical harmonics per pixel,
# so the composition weights every light by the visibility of its direction at the cost of one
# texture read, however many lights there are.
version: 1
extends: pbr_prepass.yaml
include: [fragments/ao_common.yaml]
name: dssao
description: pbr_prepass + directional occlusion (SH visibility) and one diffuse bounce.

params:
  dssao.enabled: {type: bool, default: true}
  dssao.bounce: {type: float, default: 1.0, min: 0.0, max: 10.0, description: strength of the indirect bounce (0 = none)}
  dssao.min_dist: {type: float, default: 0.25, min: 0.01, max: 1.0, description: "sender distance clamp, in units of ssao.radius"}

resources:
  direct_light: {type: texture, format: rgba16f, description: outgoing direct diffuse radiance (the senders)}
  visibility_raw: {type: texture, format: rgba16f}
  bounce_raw: {type: texture, format: rgba16f}
  visibility: {type: texture, format: rgba16f, description: "mean visibility, then band-1 SH (y, z, x), view space"}
  bounce: {type: texture, format: rgba16f, description: one-bounce irradiance}

passes:
  direct_light:
    kind: fullscreen
    description: Direct diffuse radiance of every pixel, for the occluders to send.
    when: dssao.enabled and scene.occluders > 0
    fragment: direct_light.frag
    defines: {HDR_MAX: "${64992.0 if hdr_format == 'rgba16f' else 1.0e30}"}
    buffers: {Frame: frame}
    samplers: {u_position: "${'depth' if gbuffer.position_format == 'depth' else 'gbuf_position'}", u_normal: gbuf_normal, u_albedo: gbuf_albedo}
    color: [{target: direct_light, load: dont_care}]

  dssao:
    kind: fullscreen
    description: Directional visibility (SH) and the one-bounce irradiance; depth test off.
    when: dssao.enabled and scene.occluders > 0
    fragment: dssao.frag
    defines:
      SSAO_SAMPLES: "${ssao.samples}"
      SSAO_RADIUS: "${float(ssao.radius)}"
      SSAO_BIAS: "${float(ssao.bias)}"
      AO_SCALE: 1.0
      DSSAO_MIN_DIST: "${float(dssao.min_dist)}"
    buffers: {Frame: frame, Kernel: ssao_kernel}
    samplers:
      u_position: "${'depth' if gbuffer.position_format == 'depth' else 'gbuf_position'}"
      u_normal: gbuf_normal
      u_noise: {texture: ssao_noise, filter: nearest, wrap: repeat}
      u_direct: {texture: direct_light, filter: nearest}
    color:
      - {target: visibility_raw, load: dont_care}
      - {target: bounce_raw, load: dont_care}

  dssao_blur:
    kind: fullscreen
    description: The SSAO box blur over both targets.
    when: dssao.enabled and scene.occluders > 0
    fragment: dssao_blur.frag
    defines: {AO_BLUR: "${ssao.blur_size}"}
    samplers:
      u_visibility_raw: {texture: visibility_raw, filter: nearest}
      u_bounce_raw: {texture: bounce_raw, filter: nearest}
    color:
      - {target: visibility, load: dont_care}
      - {target: bounce, load: dont_care}

  composition:
    defines: {DSSAO_BOUNCE: "${float(dssao.bounce)}"}
    samplers:
      u_visibility: {texture: visibility, optional: true, filter: nearest, local: true}
      u_bounce: {texture: bounce, optional: true, filter: nearest, local: true}

outputs:
  aovs:
    dssao_ao: {texture: visibility, select: r, default: 1, description: mean visibility of the hemisphere (the DSSAO AO)}
    dssao_sh: {texture: visibility, select: gba, channels: [Y, Z, X], default: 0, description: band-1 SH of the visibility}
    bounce: {texture: bounce, select: rgb, default: 0, description: one-bounce irradiance (before the albedo)}
    direct: {texture: direct_light, select: rgb, default: 0, description: direct diffuse radiance (the senders)}
