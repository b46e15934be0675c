# `full` with a visibility-buffer G-buffer: the scene's triangles are rasterised in compute (the
# system's scene storage blocks, lib/scene_geometry.glsl) into a per-pixel (depth, triangle id) buffer,
# and a resolve pass rebuilds the very G-buffer targets and depth the raster passes write, so SSAO,
# the composition, SSR and the AOVs run unchanged; a textured scene's images are one texture array
# (material_textures) the resolve samples with derivatives from the triangle. `gbuffer.path: raster` culls
# the visibility passes and keeps full's raster passes.
#
# Atomics: with 64-bit integer atomics (GL_NV_shader_atomic_int64; the GL layer's system define
# RGRAPH_ATOMIC_INT64) one pass per triangle kind keeps the least depth << 32 | id (stored inverted, zero
# empty, with atomicMax); otherwise two 32-bit passes, the depth first, then the id where the depth is the
# pixel's (visibility.atomics picks or forces one; the id passes then return at once).
version: 1
extends: full.yaml
name: visibility
description: full with a compute visibility-buffer rasteriser + resolve in place of the raster G-buffer passes.

params:
  # the compute resolve writes no hardware depth: every later pass reads the position target instead
  gbuffer.position_format: {default: r32f}
  visibility.resolve:
    type: enum
    choices: [compute, fragment]
    default: compute
    tune: true
    description: "compute: the resolve stores the G-buffer as images (no raster back-end: ~30x cheaper on datacenter GPUs);
      fragment: a fullscreen pass writing the targets and gl_FragDepth (needed with gbuffer.position_format=depth)"
  gbuffer.path:
    type: enum
    choices: [visibility, raster]
    default: visibility
    tune: true
    description: "visibility: compute rasteriser + resolve; raster: full's depth pre-pass and G-buffer passes"
  visibility.atomics:
    type: enum
    choices: [auto, int64, two_pass]
    default: auto
    description: "auto: 64-bit atomics where the device has them (RGRAPH_ATOMIC_INT64), else two 32-bit passes (whose
      second pair returns at once with 64-bit ones); int64: the device must have them, and the id passes are culled"
  visibility.groups: {type: int, default: 512, min: 1, max: 65535, description: work groups of 64 of the per-triangle passes}
  visibility.tile_groups: {type: int, default: 1024, min: 1, max: 65535, description: work groups of the tile passes}
  visibility.small_area: {type: int, default: 64, min: 1, max: 65536, description: "bounds (pixels) above which a triangle is binned into tiles"}
  visibility.bin_capacity: {type: int, default: 262144, min: 1024, max: 16777216, description: tile bin entries}
  visibility.cull: {type: enum, choices: [back, none], default: back, description: back-face culling (the raster passes cull back faces)}
  visibility.edge_rule:
    type: enum
    choices: [bottom_left, top_left, inclusive]
    default: bottom_left
    description: "which pixel centres on a triangle's edge it covers: as hardware does, vertices snapped to 1/256 pixel
      and exact edge functions owning the bottom (or top) and left edges in GL's y-up window coordinates (bottom_left
      is what llvmpipe does in a framebuffer object: D3D's top-left rule in the framebuffer's memory order), or
      inclusive (float edge functions, widened by 1e-6 of the area)"
  visibility.texture_size: {type: int, default: 2048, min: 1, max: 16384,
                            description: "the most texels a side of the material texture array (larger images are box-filtered down)"}

resources:
  # carried: zeroed when allocated, then each frame's compute resolve leaves them empty for the next (no clear pass)
  vis: {type: buffer, size: "${output.width * output.height * 8}", carried: true,
        description: "per pixel: triangle id, depth bits (inverted: zero is empty)"}
  vis_bins: {type: buffer, size: "${16 + visibility.bin_capacity * 8}", carried: true,
             description: "tile bins of large triangles"}
  material_textures: {type: texture, generator: material_textures, size: "${visibility.texture_size}",
                      description: "the scene's material images, a layer each (allocated only for a textured scene)"}
  material_layers: {type: buffer, generator: material_layers, description: "each object's layer per texture slot"}

passes:
  depth_prepass:
    when: "gbuffer.path != 'visibility'"
  gbuffer_lambert:
    when: "gbuffer.path != 'visibility' and ('lambert' in scene.materials or 'pbr' not in scene.materials)"
  gbuffer_pbr:
    when: "gbuffer.path != 'visibility' and 'pbr' in scene.materials"

  vis_clear:
    kind: compute
    description: "The visibility buffer empty, the tile bins too: for the fragment resolve only (the compute one leaves
      them empty for the next frame)."
    when: &fragment_resolve "gbuffer.path == 'visibility' and (visibility.resolve == 'fragment' or gbuffer.position_format == 'depth')"
    compute: vis_clear.comp
    buffers:
      Frame: frame
      VisBuffer: {buffer: vis, access: write}
      VisBins: {buffer: vis_bins, access: write}
    dispatch: {over: hdr, local_size: [8, 8]}

  vis_raster:
    kind: compute
    description: "One invocation a triangle: culling, small triangles rasterised, large ones binned (depth, or the 64-bit key)."
    when: &vis "gbuffer.path == 'visibility'"
    compute: vis_raster.comp
    defines:
      VIS_PHASE: 0
      VIS_TILES: 0
      VIS_ATOMICS: "${0 if visibility.atomics == 'auto' else 1 if visibility.atomics == 'int64' else 2}"
      VIS_CULL_BACK: "${visibility.cull == 'back'}"
      VIS_SMALL_AREA: "${visibility.small_area}"
      VIS_TILE: 32
      VIS_BIN_CAPACITY: "${visibility.bin_capacity}"
      VIS_EDGE_EPS: 1.0e-6
      VIS_EDGE_RULE: "${0 if visibility.edge_rule == 'inclusive' else 1 if visibility.edge_rule == 'top_left' else 2}"
    buffers: &vis_buffers
      Frame: frame
      VisBuffer: {buffer: vis, access: read_write}
      VisBins: {buffer: vis_bins, access: read_write}
    dispatch: {groups: ["${visibility.groups}", 1, 1], local_size: [64, 1]}

  vis_raster_tiles:
    kind: compute
    description: "One work group a bin entry (a large triangle's 32x32 tile)."
    when: *vis
    compute: vis_raster.comp
    defines:
      VIS_PHASE: 0
      VIS_TILES: 1
      VIS_ATOMICS: "${0 if visibility.atomics == 'auto' else 1 if visibility.atomics == 'int64' else 2}"
      VIS_CULL_BACK: "${visibility.cull == 'back'}"
      VIS_SMALL_AREA: "${visibility.small_area}"
      VIS_TILE: 32
      VIS_BIN_CAPACITY: "${visibility.bin_capacity}"
      VIS_EDGE_EPS: 1.0e-6
      VIS_EDGE_RULE: "${0 if visibility.edge_rule == 'inclusive' else 1 if visibility.edge_rule == 'top_left' else 2}"
    buffers: *vis_buffers
    dispatch: {groups: ["${visibility.tile_groups}", 1, 1], local_size: [128, 1]}

  vis_ids:
    kind: compute
    description: "Two-pass atomics only: the id where the triangle's depth is the pixel's (returns at once with 64-bit atomics)."
    when: &ids "gbuffer.path == 'visibility' and visibility.atomics != 'int64'"
    compute: vis_raster.comp
    defines:
      VIS_PHASE: 1
      VIS_TILES: 0
      VIS_ATOMICS: "${0 if visibility.atomics == 'auto' else 1 if visibility.atomics == 'int64' else 2}"
      VIS_CULL_BACK: "${visibility.cull == 'back'}"
      VIS_SMALL_AREA: "${visibility.small_area}"
      VIS_TILE: 32
      VIS_BIN_CAPACITY: "${visibility.bin_capacity}"
      VIS_EDGE_EPS: 1.0e-6
      VIS_EDGE_RULE: "${0 if visibility.edge_rule == 'inclusive' else 1 if visibility.edge_rule == 'top_left' else 2}"
    buffers: *vis_buffers
    dispatch: {groups: ["${visibility.groups}", 1, 1], local_size: [64, 1]}

  vis_ids_tiles:
    kind: compute
    description: "Two-pass atomics only: the ids of the binned tiles."
    when: *ids
    compute: vis_raster.comp
    defines:
      VIS_PHASE: 1
      VIS_TILES: 1
      VIS_ATOMICS: "${0 if visibility.atomics == 'auto' else 1 if visibility.atomics == 'int64' else 2}"
      VIS_CULL_BACK: "${visibility.cull == 'back'}"
      VIS_SMALL_AREA: "${visibility.small_area}"
      VIS_TILE: 32
      VIS_BIN_CAPACITY: "${visibility.bin_capacity}"
      VIS_EDGE_EPS: 1.0e-6
      VIS_EDGE_RULE: "${0 if visibility.edge_rule == 'inclusive' else 1 if visibility.edge_rule == 'top_left' else 2}"
    buffers: *vis_buffers
    dispatch: {groups: ["${visibility.tile_groups}", 1, 1], local_size: [128, 1]}

  vis_resolve_compute:
    kind: compute
    description: "Visibility buffer -> the G-buffer as images and the position target (linear depth), no hardware depth."
    when: "gbuffer.path == 'visibility' and visibility.resolve == 'compute' and gbuffer.position_format != 'depth'"
    compute: vis_resolve.comp
    defines:
      NORMAL_FORMAT: "${gbuffer.normal_format}"
      POSITION_FORMAT: "${gbuffer.position_format}"
      POSITION_COMPONENTS: "${1 if gbuffer.position_format == 'r32f' else 4}"
    buffers:
      Frame: frame
      VisBuffer: {buffer: vis, access: read_write}  # read, then left empty for the next frame
      VisBins: {buffer: vis_bins, access: write}  # its count set back to zero
      MaterialLayers: &material_layers {buffer: material_layers, when: "scene.textured > 0"}
    samplers: &vis_resolve_samplers
      u_material_textures: {texture: material_textures, when: "scene.textured > 0"}
    images:
      u_normal_out: {image: gbuf_normal, access: write}
      u_albedo_out: {image: gbuf_albedo, access: write}
      u_material_out: {image: gbuf_material, access: write}
      u_position_out: {image: gbuf_position, access: write}
      u_reflect_out: {image: gbuf_reflect, access: write, optional: true}
      u_emissive_out: {image: gbuf_emissive, access: write, optional: true}
      u_velocity_out: {image: gbuf_velocity, access: write, optional: true}
    dispatch: {over: hdr, local_size: [8, 8]}

  vis_resolve:
    kind: fullscreen
    description: Visibility buffer -> the G-buffer targets and depth of the raster path.
    when: *fragment_resolve
    fragment: vis_resolve.frag
    buffers:
      Frame: frame
      VisBuffer: vis
      MaterialLayers: *material_layers
    samplers: *vis_resolve_samplers
    color:
      - {target: gbuf_normal, load: dont_care}
      - {target: gbuf_albedo, load: dont_care}
      - {target: gbuf_material, load: dont_care}
      - {target: gbuf_reflect, load: dont_care}
      - {target: gbuf_emissive, load: dont_care}
      - {target: gbuf_position, load: clear}
      - {target: gbuf_velocity, load: dont_care}
    depth: {target: depth, load: clear, clear: 1.0, test: true, compare: always, write: true}
