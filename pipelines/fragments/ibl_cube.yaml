# Fragment over fragments/ibl.yaml: the prefiltered environment as a real cube map whose mip chain is the
# roughness ladder, instead of equirectangular levels stacked in one 2D texture. Two more once-passes: the
# environment into a cube (with its own mip chain, for filtered importance sampling), then one copy per
# roughness level prefiltering it into that mip of the prefiltered cube. The composition reads it with one
# trilinear samplerCube lookup (IBL_CUBE). Irradiance (SH9) and the BRDF LUT are ibl.yaml's.
version: 1
params:
  ibl.cube_size: {type: int, default: 128, min: 8, max: 4096, description: "face size of the environment cube (a 512-wide equirect has as many texels)"}
  ibl.prefilter_cube_size: {type: int, default: 64, min: 4, max: 2048, description: "face size of the prefiltered cube's level 0 (roughness 0)"}
resources:
  env_cube: {type: texture, dimension: cube, format: rgba32f, size: ["${ibl.cube_size}", "${ibl.cube_size}"], mips: full,
             filter: mipmap, description: "the environment as a cube, with its mip chain"}
  prefiltered_cube: {type: texture, dimension: cube, format: rgba16f, mips: "${ibl.levels}", filter: mipmap,
                     size: ["${ibl.prefilter_cube_size}", "${ibl.prefilter_cube_size}"],
                     description: "level k: the environment prefiltered at roughness k / (ibl.levels - 1)"}
passes:
  ibl_env_cube:
    kind: compute
    description: "once: the equirectangular environment into each face of a cube, then its mip chain"
    when: scene.environment > 0
    once: true
    compute: ibl_env_cube.comp
    samplers: {u_environment: environment}
    images: {u_cube: {image: env_cube, access: write, generate_mips: true}}
    dispatch: {groups: ["${(ibl.cube_size + 7) // 8}", "${(ibl.cube_size + 7) // 8}", 6], local_size: [8, 8]}
  ibl_prefilter_cube:
    kind: compute
    description: "once, a copy per roughness level: the cube prefiltered with GGX into that mip"
    when: scene.environment > 0
    once: true
    repeat: {count: "${ibl.levels}"}
    compute: ibl_prefilter_cube.comp
    defines: {IBL_LEVELS: "${ibl.levels}", IBL_SAMPLES: "${ibl.samples}"}
    samplers: {u_env: {texture: env_cube, filter: mipmap}}
    images: {u_out: {image: prefiltered_cube, access: write, mip: "${repeat.index}"}}
    uniforms: {u_roughness: "${repeat.index / (ibl.levels - 1)}"}
    dispatch:
      groups: ["${(max(1, ibl.prefilter_cube_size // 2 ** repeat.index) + 7) // 8}",
               "${(max(1, ibl.prefilter_cube_size // 2 ** repeat.index) + 7) // 8}", 6]
      local_size: [8, 8]
  composition:
    defines: {IBL_CUBE: 1}
    samplers:
      u_prefiltered: {texture: prefiltered_cube, optional: true, filter: mipmap}
