# Deferred with Unreal's PBR material: a second G-buffer pass (same state, its own fragment shader)
# writes the material id and PBR parameters; the composition branches on the id.
version: 1
extends: deferred.yaml
name: pbr
description: deferred + PBR G-buffer pass; composition branches on the material id.

params:
  pbr.fresnel:
    type: enum
    choices: [spherical_gaussian, schlick_pow5]
    default: spherical_gaussian
    description: Fresnel term; schlick_pow5 is the practice's (1 - v.h)^5 alternative
  pbr.multiscatter:
    type: bool
    default: true
    description: "ambient and IBL energy-conserving (Fdez-Aguera 2019: multiple-scattering specular, diffuse of what the specular leaves); false: Unreal's split sum as the practice gives it"

passes:
  gbuffer_lambert:
    description: Lambert objects into the G-buffer.
    # or the scene has no PBR object either: someone must clear the G-buffer (an empty scene shows the background)
    when: "'lambert' in scene.materials or 'pbr' not in scene.materials"
    draw: {materials: [lambert]}

  gbuffer_pbr:
    kind: raster
    description: PBR objects into the same G-buffer (loads what the Lambert pass wrote).
    when: "'pbr' in scene.materials"
    vertex: gbuffer.vert
    fragment: gbuffer_pbr.frag
    draw: {materials: [pbr]}
    buffers: {Frame: frame}
    color:
      - {target: gbuf_normal, load: load}
      - {target: gbuf_albedo, load: load}
      - {target: gbuf_material, load: load}
      - {target: gbuf_reflect, load: load}
      - {target: gbuf_emissive, load: load}
      - {target: gbuf_position, load: load}
      - {target: gbuf_velocity, load: load}
    depth: {target: depth, load: load, compare: less, write: true}
    cull: back

  composition:
    defines:
      MATERIAL_PBR_ENABLED: "${'pbr' in scene.materials}"
      FRESNEL_SCHLICK_POW: "${pbr.fresnel == 'schlick_pow5'}"
      PBR_MULTISCATTER: "${pbr.multiscatter}"
