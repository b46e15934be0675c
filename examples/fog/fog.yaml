# Exponential distance fog on top of the built-in deferred pipeline: YAML and GLSL only.
# Walked through step by step in docs/writing-a-pass.md.
version: 1
extends: deferred            # a built-in name; this file lists only what it adds or changes
name: fog
description: deferred + exponential distance fog as a compute pass (in place on the lit image).

params:
  fog.enabled: {type: bool, default: true, description: "run the fog pass at all (false: exactly the deferred image)"}
  fog.density: {type: float, default: 0.08, min: 0.001, max: 10.0, description: "extinction per view unit: f = exp(-density * distance)"}
  fog.color: {type: vec3, default: [0.35, 0.38, 0.42], description: linear RGB the image fades to}

resources:
  # f per pixel, for the `fog` AOV; r32f when the lit image is rgba32f, for precise tests
  fog_factor: {type: texture, format: "${'r32f' if hdr_format == 'rgba32f' else 'r16f'}"}

passes:
  fog:
    kind: compute
    description: Blend the lit image towards the fog colour by exp(-density * distance).
    when: fog.enabled                         # false: culled, fog_factor never allocated
    compute: fog.comp                         # found next to this file
    defines:
      HDR_IMAGE_FORMAT: "${hdr_format}"       # image format qualifiers must match the textures
      FOG_IMAGE_FORMAT: "${'r32f' if hdr_format == 'rgba32f' else 'r16f'}"
    uniforms:
      u_density: "${fog.density}"
      u_fog_color: "${fog.color}"
    buffers: {Frame: frame}
    samplers:
      # the same choice every screen pass of the base makes: the depth buffer by default
      u_position: "${'depth' if gbuffer.position_format == 'depth' else 'gbuf_position'}"
    images:
      u_lit: {image: hdr, access: read_write}   # the composition's output, fogged in place
      u_fog: {image: fog_factor, access: write}
    dispatch: {over: hdr, local_size: [8, 8]}

outputs:
  # color stays `hdr` (inherited): the fog pass rewrites it, so it is the output whether or not fog runs
  aovs:
    fog: {texture: fog_factor, select: r, default: 1.0, description: "fog factor f (1 = clear; 0 = background); 1 when culled"}
