# A directional shadow map with PCF, written as data: a depth pass rendered from the sun's camera
# (camera: {light: sun} — an orthographic view fitted to the scene's bounds), then a forward pass from
# the scene camera that looks each pixel up in it through a comparison sampler (sampler2DShadow) and
# filters the result over pcf x pcf texels. Runs on any scene with a directional light named `sun`
# (the built-in `sunlit`): rgraph render shadow_map/shadow_map.yaml sunlit -o sun.exr (after rgraph examples shadow_map)
version: 1
name: shadow_map
description: directional shadow map (depth from the sun, comparison sampler, PCF) and a forward Lambert pass.

params:
  shadow.resolution: {type: int, default: 1024, min: 16, max: 8192, description: "shadow map size, texels a side"}
  shadow.pcf: {type: int, default: 3, min: 1, max: 9, description: "PCF kernel width, texels (odd): softer edges, more taps"}
  shadow.slope_bias: {type: float, default: 2.0, min: 0, max: 16, description: "depth bias scaled by the depth slope (polygon offset factor)"}
  shadow.constant_bias: {type: float, default: 4.0, min: 0, max: 1000, description: "constant depth bias (polygon offset units)"}
  shadow.normal_bias: {type: float, default: 1.0, min: 0, max: 8, description: "lookup offset along the surface normal, texels"}

resources:
  shadow_map: {type: texture, format: depth32f, size: ["${shadow.resolution}", "${shadow.resolution}"], filter: linear}
  color: {type: texture, format: rgba16f}
  visibility: {type: texture, format: r16f}
  depth: {type: texture, format: depth32f}

passes:
  shadow_depth:
    kind: raster
    description: scene depth as the sun sees it (the built-in depth-only vertex shader, no fragment stage)
    camera: {light: sun}
    vertex: depth_prepass.vert
    depth: {target: shadow_map, bias: ["${shadow.slope_bias}", "${shadow.constant_bias}"]}
    cull: none  # both faces: thin and open objects cast shadows too

  lit:
    kind: raster
    description: Lambert from every light, the sun's term times its shadow-map visibility
    vertex: gbuffer.vert
    fragment: shadow_lit.frag
    samplers:
      u_shadow_map: {texture: shadow_map, compare: less_equal, filter: linear}
    uniforms:
      u_sun: "${scene.light.sun.index}"
      u_pcf: "${shadow.pcf}"
      u_normal_bias: "${shadow.normal_bias}"
    color:
      - {target: color, clear: [0.0, 0.0, 0.0, 1.0]}
      - {target: visibility, clear: [1.0, 1.0, 1.0, 1.0]}
    depth: {target: depth}

outputs:
  color: color
  aovs:
    visibility: {texture: visibility, select: r, description: "the sun's shadow-map visibility (1 lit, 0 shadowed)"}
    shadow_depth: {texture: shadow_map, select: r, description: "the sun's depth map (its own size, resampled)"}
