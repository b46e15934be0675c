# Fragment: shadow maps for the lights that cast shadows (scene lights with `shadow:`), and their use in
# the composition. One depth pass per shadow map: a directional light's orthographic view fitted to the
# scene (or each of its cascades) into its slot of one atlas; each of a point light's six cube faces into
# that light's cube of one cube-map array. The composition multiplies each light's term by its
# comparison-sampled, PCF-filtered visibility (lib/shadows.glsl). On a scene where no light (or no light
# of a kind) casts shadows those passes repeat 0 times (culled, and `plan` says so), their texture is never
# allocated and the composition is exactly the one without it.
params:
  shadow.slope_bias: {type: float, default: 1.5, min: 0.0, max: 16.0, description: "depth-pass polygon offset factor (scaled by the depth slope)"}
  shadow.constant_bias: {type: float, default: 2.0, min: 0.0, max: 1000.0, description: "depth-pass polygon offset units"}
  shadow.columns: {type: int, default: 4, min: 1, max: 8, description: "atlas slots per row (directional lights' maps)"}
  shadow.resolution: {type: int, default: 0, min: 0, max: 8192, description: "every shadow map's size, texels a side (0: the scene's largest light resolution)"}
  shadow.pcf: {type: int, default: 0, min: 0, max: 9, description: "PCF width for every light, texels, odd (0: each light's own)"}
  shadow.bias: {type: float, default: -1.0, min: -1.0, max: 64.0, description: "lookup bias along the light for every light, texels (-1: each light's own)"}
  shadow.normal_bias: {type: float, default: -1.0, min: -1.0, max: 64.0, description: "normal bias for every light, texels (-1: each light's own)"}
  shadow.aov_light: {type: int, default: -1, min: -1, max: 63, description: "the light the shadow AOV shows (-1: the first that casts shadows)"}
resources:
  shadow_aov: {type: texture, format: r16f, description: "AOV only: one light's visibility"}
  shadow_atlas:
    type: texture
    format: depth32f
    # one slot per directional map, each as large as the largest light's resolution
    size: ["${max(1, shadow.resolution or scene.shadow_resolution) * max(1, min(scene.shadow_atlas_views, shadow.columns))}",
           "${max(1, shadow.resolution or scene.shadow_resolution) * max(1, ceil(scene.shadow_atlas_views / shadow.columns))}"]
    filter: linear
    description: "the directional lights' shadow maps, one slot each (not allocated when none casts shadows)"
  shadow_cubes:
    type: texture
    format: depth32f
    dimension: cube_array
    layers: "${max(1, scene.shadow_cubes)}"
    size: ["${max(1, shadow.resolution or scene.shadow_resolution)}", "${max(1, shadow.resolution or scene.shadow_resolution)}"]
    filter: linear
    description: "the point lights' shadows, one depth cube each (not allocated when none casts shadows)"
passes:
  shadow_maps:
    kind: raster
    description: "scene depth from shadow view i (a directional light or one of its cascades) into atlas slot i"
    repeat: {count: "${scene.shadow_atlas_views}"}
    camera: {shadow: "${repeat.index}"}
    viewport: ["${repeat.index % shadow.columns * (shadow.resolution or scene.shadow_resolution)}",
               "${repeat.index // shadow.columns * (shadow.resolution or scene.shadow_resolution)}",
               "${shadow.resolution or scene.shadow_resolution}", "${shadow.resolution or scene.shadow_resolution}"]
    vertex: depth_prepass.vert
    depth: {target: shadow_atlas, bias: ["${shadow.slope_bias}", "${shadow.constant_bias}"]}
    cull: none   # both faces cast: open and thin objects too
  point_shadow_maps:
    kind: raster
    description: "scene depth from a point light's cube face (shadow view atlas views + i) into layer-face i of the cube array"
    repeat: {count: "${6 * scene.shadow_cubes}"}
    camera: {shadow: "${scene.shadow_atlas_views + repeat.index}"}
    vertex: depth_prepass.vert
    depth: {target: shadow_cubes, layer: "${repeat.index}", bias: ["${shadow.slope_bias}", "${shadow.constant_bias}"]}
    cull: none
  composition:
    samplers:
      u_shadow_atlas: {texture: shadow_atlas, compare: less_equal, filter: linear, optional: true}
      u_shadow_cubes: {texture: shadow_cubes, compare: less_equal, filter: linear, optional: true}
    uniforms:
      u_shadow_columns: "${shadow.columns}"
      u_shadow_slot: "${max(1, shadow.resolution or scene.shadow_resolution)}"
      u_shadow_override: ["${shadow.pcf}", "${shadow.bias}", "${shadow.normal_bias}", 0]
  aov_shadow:
    kind: fullscreen
    description: "AOV only, culled unless --aov shadow: one light's shadow-map visibility (what the composition uses)"
    when: scene.shadowed_lights > 0
    fragment: aov_shadow.frag
    samplers:
      u_position: "${'depth' if gbuffer.position_format == 'depth' else 'gbuf_position'}"
      u_normal: gbuf_normal
      u_shadow_atlas: {texture: shadow_atlas, compare: less_equal, filter: linear, optional: true}
      u_shadow_cubes: {texture: shadow_cubes, compare: less_equal, filter: linear, optional: true}
    uniforms:
      u_light: "${shadow.aov_light}"
      u_shadow_columns: "${shadow.columns}"
      u_shadow_slot: "${max(1, shadow.resolution or scene.shadow_resolution)}"
      u_shadow_override: ["${shadow.pcf}", "${shadow.bias}", "${shadow.normal_bias}", 0]
    color: [{target: shadow_aov}]
outputs:
  aovs:
    shadow: {texture: shadow_aov, select: r, default: 1.0, description: "shadow-map visibility of shadow.aov_light (1 where no light casts shadows)"}
    shadow_map: {texture: shadow_atlas, select: r, default: 1.0, description: "the directional shadow atlas's depths (resampled to the output)"}
