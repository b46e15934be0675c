# SSAO the way the classic OpenGL tutorials write it, from scratch: a G-buffer of VIEW-SPACE POSITIONS
# (not depth), normals and albedo written with plain `uniform mat4 model, view, projection`; a hemisphere
# kernel given as a plain `uniform vec3 u_samples[64]` array; 4x4 rotation noise in the tangent plane
# (z = 0); a 4x4 box blur; a lighting pass with the light's world position as a uniform. Every value the
# shaders need comes from the YAML: per-draw uniforms from the objects, the camera and the light from the
# scene.   rgraph render tutorial_ssao/tutorial_ssao.yaml corner -o ssao.exr --aov ao (after rgraph examples tutorial_ssao)
version: 1
name: tutorial_ssao
description: classic tutorial-style SSAO (position G-buffer, uniform-array kernel, 4x4 noise, box blur).

params:
  ssao.radius: {type: float, default: 0.5, min: 0.01, max: 10.0, description: "hemisphere radius, view units"}
  ssao.bias: {type: float, default: 0.025, min: 0.0, max: 1.0, description: "depth bias against self-occlusion"}
  ssao.samples: {type: int, default: 64, min: 1, max: 64, description: "kernel samples used (of the 64 given)"}

resources:
  g_position: {type: texture, format: rgba32f, description: "view-space position, w = 1 on geometry"}
  g_normal: {type: texture, format: rgba16f, description: "view-space normal"}
  g_albedo: {type: texture, format: rgba8}
  depth: {type: texture, format: depth32f}
  noise: {type: texture, generator: noise, size: 4, seed: 3, mode: rotation}
  ssao_raw: {type: texture, format: r16f}
  ssao_blurred: {type: texture, format: r16f}
  lit: {type: texture, format: rgba16f}

passes:
  geometry:
    kind: raster
    description: the G-buffer, one draw per object with its model matrix and colour as uniforms
    vertex: tutorial_gbuffer.vert
    fragment: tutorial_gbuffer.frag
    draw:
      uniforms: {model: "${object.model}", u_albedo: "${object.albedo}"}
    uniforms:
      view: "${scene.camera.view}"
      projection: "${scene.camera.projection}"
    color:
      - {target: g_position}
      - {target: g_normal}
      - {target: g_albedo}
    depth: {target: depth}

  ssao:
    kind: fullscreen
    description: occlusion of the normal-oriented hemisphere from the position buffer
    fragment: tutorial_ssao.frag
    samplers:
      g_position: g_position
      g_normal: g_normal
      tex_noise: noise
    uniforms:
      projection: "${scene.camera.projection}"
      radius: "${ssao.radius}"
      bias: "${ssao.bias}"
      kernel_size: "${ssao.samples}"
      # 64 points in the +z hemisphere, denser near the centre (scale 0.1 + 0.9 (i/64)^2); seed 7
      u_samples: [
      [-0.0034, -0.0206, 0.0146],
      [-0.0194, 0.0016, 0.0978],
      [0.0001, -0.0000, 0.0012],
      [-0.0308, 0.0192, 0.0100],
      [-0.0763, 0.0077, 0.0474],
      [-0.0329, 0.0233, 0.0070],
      [0.0045, 0.0059, 0.0145],
      [-0.0019, -0.0083, 0.0064],
      [0.0213, 0.0037, 0.0038],
      [0.1012, 0.0124, 0.0213],
      [0.0289, 0.0142, 0.0384],
      [-0.0179, 0.0265, 0.0896],
      [-0.0156, -0.0042, 0.0005],
      [0.0047, 0.0734, 0.0339],
      [0.0576, -0.0453, 0.0814],
      [0.0015, 0.0265, 0.0133],
      [-0.0521, -0.1220, 0.0659],
      [0.0514, -0.1120, 0.0951],
      [0.0126, -0.0114, 0.0684],
      [0.0060, 0.1391, 0.0387],
      [0.0765, 0.0941, 0.1365],
      [-0.0076, -0.0046, 0.0046],
      [-0.1018, 0.0272, 0.0629],
      [-0.0039, 0.0148, 0.0367],
      [0.1654, 0.1207, 0.0297],
      [-0.1367, 0.0293, 0.0085],
      [-0.0681, 0.0363, 0.0021],
      [0.1097, 0.0769, 0.0664],
      [0.1364, 0.1075, 0.0473],
      [0.0947, -0.1792, 0.1770],
      [-0.0661, -0.1353, 0.1250],
      [-0.1950, -0.0584, 0.0327],
      [0.1454, -0.0542, 0.0817],
      [-0.1066, -0.0945, 0.0617],
      [-0.0259, 0.0446, 0.0415],
      [-0.0396, 0.2331, 0.1139],
      [0.0195, 0.0104, 0.0111],
      [0.0073, 0.0998, 0.0370],
      [-0.1675, 0.2253, 0.1471],
      [0.1042, 0.0895, 0.0899],
      [0.0461, -0.1225, 0.2984],
      [-0.2847, 0.0660, 0.1966],
      [0.4717, -0.0966, 0.0609],
      [-0.0059, -0.0152, 0.0035],
      [0.0039, -0.4402, 0.1030],
      [-0.0050, -0.0994, 0.1053],
      [0.0283, -0.2278, 0.2709],
      [0.0451, -0.1300, 0.4924],
      [-0.3901, -0.4425, 0.0689],
      [-0.4372, 0.0097, 0.3721],
      [0.0592, 0.0769, 0.0492],
      [-0.6421, 0.0269, 0.0852],
      [0.1222, 0.4925, 0.2286],
      [-0.1099, -0.1403, 0.5718],
      [-0.2606, 0.2680, 0.1651],
      [-0.1435, 0.3480, 0.4131],
      [0.4221, 0.1634, 0.1194],
      [-0.3595, -0.0544, 0.4463],
      [0.0715, 0.4108, 0.3116],
      [0.2304, 0.1287, 0.2318],
      [0.0506, -0.0901, 0.3228],
      [-0.0287, 0.2199, 0.2168],
      [0.0202, -0.0037, 0.0252],
      [-0.1257, 0.4111, 0.3306]]
    color: [{target: ssao_raw}]

  blur:
    kind: fullscreen
    description: 4x4 box blur (the noise tile's size), removing the noise pattern
    fragment: tutorial_blur.frag
    samplers: {ssao_input: ssao_raw}
    color: [{target: ssao_blurred}]

  lighting:
    kind: fullscreen
    description: Lambert from the scene's first light, ambient times the blurred occlusion
    fragment: tutorial_lighting.frag
    samplers:
      g_position: g_position
      g_normal: g_normal
      g_albedo: g_albedo
      ssao: ssao_blurred
    uniforms:
      view: "${scene.camera.view}"
      light_position: "${scene.light.light0.position}"
      light_color: "${scene.light.light0.color}"
      light_intensity: "${scene.light.light0.intensity}"
      ambient: "${scene.ambient}"
    color: [{target: lit}]

outputs:
  color: lit
  aovs:
    ao: {texture: ssao_blurred, select: r, description: blurred ambient occlusion (1 = open)}
    position: {texture: g_position, select: rgb, channels: [X, Y, Z], description: view-space position}
