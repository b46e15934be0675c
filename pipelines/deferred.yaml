# The course's base: a G-buffer pass for Lambert materials and a composition pass.
# Other pipelines extend this file (pipelines/ssao.yaml is this plus three passes).
version: 1
name: deferred
description: G-buffer (normal, albedo, material id, emissive; position from the depth buffer) and Lambert composition.

params:
  hdr_format:
    type: enum
    choices: [rgba16f, rgba32f]
    default: rgba16f
    description: format of the lit image; rgba16f values are clamped below 65504
  gbuffer.position_format:
    type: enum
    choices: [depth, r32f, rgba16f, rgba32f]
    default: depth
    description: "depth: no target, position rebuilt from the depth buffer; r32f: linear depth target (4 B/px); rgba: view-space position + depth"
  gbuffer.normal_format:
    type: enum
    choices: [rgba16f, rgba32f]
    default: rgba16f
    description: view-space normal + roughness
  ao.ambient_only:
    type: bool
    default: false
    description: apply AO to the ambient term only (the practice multiplies all lighting)

resources:
  frame: {type: buffer, generator: frame}
  gbuf_position: {type: texture, format: "${'r32f' if gbuffer.position_format == 'depth' else gbuffer.position_format}",
                  description: "only with gbuffer.position_format != depth (else unread: never allocated)"}
  gbuf_normal: {type: texture, format: "${gbuffer.normal_format}"}
  gbuf_albedo: {type: texture, format: rgba8}
  gbuf_emissive: {type: texture, format: rgba16f}
  gbuf_material: {type: texture, format: r8ui}
  gbuf_reflect: {type: texture, format: r8, description: "SSR reflectivity; dropped (never allocated) when nothing reads it"}
  gbuf_velocity: {type: texture, format: rg16f, description: "screen motion since last frame (uv); dropped (never allocated) unless a pass reads it (TAA)"}
  depth: {type: texture, format: depth32f}
  hdr: {type: texture, format: "${hdr_format}"}
  ambient_specular: {type: texture, format: "${hdr_format}",
                     description: "the composition's occluded ambient specular, what SSR's hits replace; dropped (never allocated) when nothing reads it"}
  position_aov: {type: texture, format: rgba32f, description: "view-space P + depth at any position format (AOV only)"}

passes:
  gbuffer_lambert:
    kind: raster
    description: Every object into the G-buffer as Lambert (the base pipeline shades all materials so).
    vertex: gbuffer.vert
    fragment: gbuffer_lambert.frag
    draw: scene
    buffers: {Frame: frame}
    # No colour target is cleared by default: the depth buffer marks the background (1.0), and every
    # reader looks at the others only where there is geometry. Clears cost as much as writes on a GPU
    # with few ROPs. (A texture read back as an AOV is cleared anyway: see the README.) Targets are
    # dropped, and never allocated, when nothing reads them: the position target unless
    # gbuffer.position_format asks for one (its clear marks the background for its readers), emissive
    # + occlusion in scenes with neither emission nor textures, reflectivity without SSR.
    # Locations follow shaders/lib/gbuffer_out.glsl.
    color:
      - {target: gbuf_normal, load: dont_care}
      - {target: gbuf_albedo, load: dont_care}
      - {target: gbuf_material, load: dont_care}
      - {target: gbuf_reflect, load: dont_care}
      - {target: gbuf_emissive, load: dont_care}
      - {target: gbuf_position, load: clear}
      - {target: gbuf_velocity, load: dont_care}
    depth: {target: depth, load: clear, clear: 1.0, compare: less, write: true}
    cull: back

  composition:
    kind: fullscreen
    description: Light the G-buffer; branch on the material id.
    fragment: composition.frag
    defines:
      MATERIAL_PBR_ENABLED: 0
      AO_AMBIENT_ONLY: "${ao.ambient_only}"
      HDR_MAX: "${64992.0 if hdr_format == 'rgba16f' else 1.0e30}"
    buffers: {Frame: frame}
    samplers:
      u_position: "${'depth' if gbuffer.position_format == 'depth' else 'gbuf_position'}"
      # local: read only at the invocation's own pixel, so the lit image may take the memory of a
      # G-buffer target this pass reads last (in-place aliasing; see the README)
      u_normal: {texture: gbuf_normal, local: true}
      u_albedo: {texture: gbuf_albedo, local: true}
      u_emissive: {texture: gbuf_emissive, local: true, when: "scene.emissive > 0 or scene.textured > 0"}
      u_material: {texture: gbuf_material, local: true}
    # location 1: the ambient specular it added (shaders/composition.frag), read only by SSR's apply
    color:
      - {target: hdr, load: dont_care}
      - {target: ambient_specular, load: dont_care}

  aov_position:
    kind: fullscreen
    description: "AOV only, culled unless --aov P or Z: view-space position and depth, unpacked."
    fragment: aov_position.frag
    buffers: {Frame: frame}
    samplers: {u_position: "${'depth' if gbuffer.position_format == 'depth' else 'gbuf_position'}"}
    color: [{target: position_aov, load: dont_care}]

outputs:
  color: hdr
  aovs:
    P: {texture: position_aov, select: rgb, channels: [X, Y, Z], description: view-space position}
    Z: {texture: position_aov, select: a, description: linear view depth (0 on background)}
    N: {texture: gbuf_normal, select: rgb, channels: [X, Y, Z], description: view-space normal}
    albedo: {texture: gbuf_albedo, select: rgb}
    emissive: {texture: gbuf_emissive, select: rgb}
    material: {texture: gbuf_material, select: r, description: "material id (0 background, 1 lambert, 2 pbr)"}
    roughness: {texture: gbuf_normal, select: a, description: perceptual roughness (before the floor)}
    metallic: {texture: gbuf_albedo, select: a}
    occlusion: {texture: gbuf_emissive, select: a, description: the material's occlusion texture}
    reflectivity: {texture: gbuf_reflect, select: r, description: SSR reflectivity}
