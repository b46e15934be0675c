# Fragment: image-based lighting from the scene's `environment:` (an equirectangular HDR file or a
# procedural sky) by the split sum (Karis 2013). Three passes run ONCE per plan (when its executor is
# made), not per frame: the irradiance as 9 spherical-harmonic coefficients, the environment prefiltered
# with GGX at `ibl.levels` roughness levels (filtered importance sampling against fireflies), and the BRDF
# LUT (or Karis' analytic fit with ibl.brdf=analytic). The composition replaces the constant ambient with
# diffuse x irradiance + prefiltered(R, roughness) x (F0 A + B), SSAO/DSSAO occluding it as before, and
# shows the environment behind the geometry. A scene without `environment:` culls all of it (and
# allocates none of it): its image is exactly the pipeline's without this fragment.
params:
  ibl.environment_size: {type: int, default: 512, min: 16, max: 8192, description: "equirectangular width the environment is resampled to (height: half)"}
  ibl.prefilter_size: {type: int, default: 128, min: 8, max: 2048, description: "equirectangular width of each prefiltered level"}
  ibl.levels: {type: int, default: 6, min: 2, max: 12, description: "prefiltered roughness levels (0, 1/(n-1), ..., 1)"}
  ibl.samples: {type: int, default: 128, min: 1, max: 4096, description: "GGX samples per prefiltered texel"}
  ibl.brdf: {type: enum, choices: [lut, analytic], default: lut, description: "split-sum BRDF factor: integrated LUT or Karis' analytic fit"}
  ibl.lut_size: {type: int, default: 64, min: 8, max: 512, description: "BRDF LUT size (N.V x roughness)"}
  ibl.lut_samples: {type: int, default: 512, min: 16, max: 8192, description: "GGX samples per LUT texel"}
resources:
  environment: {type: texture, generator: environment, size: ["${ibl.environment_size}", "${ibl.environment_size // 2}"],
                format: rgba32f, description: "the scene's environment, resampled, with its mip chain (float32: a sun
                of 1e6 would clip at fp16's 65504 and lose most of its light)"}
  irradiance_sh: {type: buffer, usage: storage, size: 144, description: "9 RGB SH coefficients of the irradiance (vec4 each)"}
  prefiltered: {type: texture, format: rgba32f, filter: linear,
                size: ["${ibl.prefilter_size}", "${ibl.prefilter_size // 2 * ibl.levels}"]}
  brdf_lut: {type: texture, format: rg16f, filter: linear, size: ["${ibl.lut_size}", "${ibl.lut_size}"]}
  irradiance_aov: {type: texture, format: rgba16f, description: "AOV only"}
passes:
  ibl_irradiance:
    kind: compute
    description: "once: the environment's irradiance as 9 SH coefficients (one work group, a reduction)"
    when: scene.environment > 0
    once: true
    compute: ibl_sh.comp
    samplers: {u_environment: {texture: environment, filter: nearest}}
    buffers: {IrradianceSH: {buffer: irradiance_sh, access: write}}
    dispatch: {groups: [1, 1, 1], local_size: [128, 1]}
  ibl_prefilter:
    kind: compute
    description: "once: GGX-prefiltered environment, one roughness level per band"
    when: scene.environment > 0
    once: true
    compute: ibl_prefilter.comp
    defines: {IBL_LEVELS: "${ibl.levels}", IBL_SAMPLES: "${ibl.samples}"}
    samplers: {u_environment: environment}
    images: {u_out: {image: prefiltered, access: write}}
    dispatch: {over: prefiltered, local_size: [8, 8]}
  ibl_brdf_lut:
    kind: compute
    description: "once: the split sum's BRDF factor (A, B) over N.V x roughness"
    when: scene.environment > 0 and ibl.brdf == 'lut'
    once: true
    compute: ibl_brdf_lut.comp
    defines: {IBL_LUT_SAMPLES: "${ibl.lut_samples}"}
    images: {u_lut: {image: brdf_lut, access: write}}
    dispatch: {over: brdf_lut, local_size: [8, 8]}
  composition:
    defines:
      IBL_LEVELS: "${ibl.levels}"
      IBL_ANALYTIC_BRDF: "${ibl.brdf == 'analytic'}"
    samplers:
      u_prefiltered: {texture: prefiltered, optional: true, filter: linear}
      u_environment: {texture: environment, optional: true, when: scene.environment > 0}
      u_brdf_lut: {texture: brdf_lut, optional: true, filter: linear}
    buffers:
      IrradianceSH: {buffer: irradiance_sh, optional: true}
  aov_irradiance:
    kind: fullscreen
    description: "AOV only, culled unless --aov irradiance: E(N) from the SH coefficients at every pixel"
    when: scene.environment > 0
    fragment: aov_irradiance.frag
    samplers:
      u_position: "${'depth' if gbuffer.position_format == 'depth' else 'gbuf_position'}"
      u_normal: gbuf_normal
    buffers: {IrradianceSH: irradiance_sh}
    color: [{target: irradiance_aov}]
outputs:
  aovs:
    irradiance: {texture: irradiance_aov, select: rgb, default: 0.0, description: "diffuse IBL irradiance at the pixel's normal"}
    prefiltered: {texture: prefiltered, select: rgb, default: 0.0, description: "the prefiltered levels, roughness 0 at the bottom (resampled)"}
