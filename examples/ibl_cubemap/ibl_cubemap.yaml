# LearnOpenGL's "PBR > IBL" chapters written as an rgraph pipeline: no atlas, no Python, each step a pass
# over a real cube map (your own copy: rgraph examples ibl_cubemap):
#   1. the equirectangular HDR onto the six faces of a cube (a fullscreen pass per face: `face:` views),
#      the cube's mip chain built after it (generate_mips);
#   2. the diffuse irradiance convolved into a 32x32 cube;
#   3. the specular environment prefiltered into a 128x128 cube, one roughness per mip level (a repeat
#      over mips x faces: `mip:` and `face:` views from ${repeat.index});
#   4. the split sum's BRDF LUT;
#   5. the built-in PBR composition reading them (IBL_CUBE, IBL_IRRADIANCE_CUBE).
# Steps 1-4 run once; their results are kept across processes (rgraph cache info).
#   rgraph render ibl_cubemap/ibl_cubemap.yaml sky_spheres -o ibl_cubemap.exr --png ibl_cubemap.png
version: 1
extends: ibl
name: ibl_cubemap
description: the LearnOpenGL IBL chapters as passes over cube maps (equirect -> cube, irradiance, prefilter mips, BRDF LUT).

params:
  lo.cube_size: {type: int, default: 256, min: 16, max: 2048, description: "face size of the environment cube"}
  lo.irradiance_size: {type: int, default: 32, min: 4, max: 256, description: "face size of the irradiance cube"}
  lo.irradiance_steps: {type: int, default: 48, min: 4, max: 512, description: "azimuth and elevation steps of the convolution"}
  lo.prefilter_size: {type: int, default: 128, min: 8, max: 1024, description: "face size of the prefilter cube's level 0"}
  lo.samples: {type: int, default: 256, min: 8, max: 4096, description: "GGX samples per prefiltered texel"}

resources:
  env_cubemap: {type: texture, dimension: cube, format: rgba16f, size: ["${lo.cube_size}", "${lo.cube_size}"], mips: full}
  irradiance_map: {type: texture, dimension: cube, format: rgba16f, size: ["${lo.irradiance_size}", "${lo.irradiance_size}"]}
  prefilter_map: {type: texture, dimension: cube, format: rgba16f, size: ["${lo.prefilter_size}", "${lo.prefilter_size}"],
                  mips: "${ibl.levels}"}
  brdf_lut_map: {type: texture, format: rg16f, size: [512, 512]}

passes:
  equirect_to_cube:
    kind: fullscreen
    when: scene.environment > 0
    once: true
    repeat: {count: 6}
    fragment: equirect_to_cube.frag
    samplers: {u_equirect: environment}
    uniforms: {u_face: "${repeat.index}", u_face_size: "${float(lo.cube_size)}"}
    # the last face's copy builds the chain (of every face, from their level 0)
    color: [{target: env_cubemap, face: "${repeat.index}", load: dont_care, generate_mips: "${repeat.last}"}]
  irradiance:
    kind: fullscreen
    when: scene.environment > 0
    once: true
    repeat: {count: 6}
    fragment: irradiance_convolution.frag
    samplers: {u_environment: {texture: env_cubemap, filter: mipmap}}
    uniforms: {u_face: "${repeat.index}", u_face_size: "${float(lo.irradiance_size)}", u_steps: "${lo.irradiance_steps}"}
    color: [{target: irradiance_map, face: "${repeat.index}", load: dont_care}]
  prefilter:
    kind: fullscreen
    when: scene.environment > 0
    once: true
    repeat: {count: "${6 * ibl.levels}"}
    fragment: prefilter.frag
    samplers: {u_environment: {texture: env_cubemap, filter: mipmap}}
    uniforms:
      u_face: "${repeat.index % 6}"
      u_face_size: "${float(max(1, lo.prefilter_size // 2 ** (repeat.index // 6)))}"
      u_roughness: "${(repeat.index // 6) / (ibl.levels - 1)}"
      u_samples: "${lo.samples}"
    color: [{target: prefilter_map, face: "${repeat.index % 6}", mip: "${repeat.index // 6}", load: dont_care}]
  brdf_lut:
    kind: fullscreen
    when: scene.environment > 0
    once: true
    fragment: brdf.frag
    uniforms: {u_samples: 1024}
    color: [{target: brdf_lut_map, load: dont_care}]
  composition:
    defines: {IBL_CUBE: 1, IBL_IRRADIANCE_CUBE: 1}
    samplers:
      u_prefiltered: {texture: prefilter_map, optional: true, filter: mipmap}
      u_irradiance: {texture: irradiance_map, optional: true, filter: linear}
      u_brdf_lut: {texture: brdf_lut_map, optional: true, filter: linear}
    buffers:
      IrradianceSH: null
