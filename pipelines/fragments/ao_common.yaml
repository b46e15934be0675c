# Fragment: the SSAO kernel and noise and their params, shared by SSAO and DSSAO.
params:
  ssao.samples: {type: int, default: 64, min: 8, max: 128, description: kernel size}
  # lengths in scene units: bounded only to stay finite, since a scene may be millimetres or kilometres across
  ssao.radius: {type: float, unit: length, default: 0.5, min: 1.0e-6, max: 1.0e6, description: hemisphere radius (scene units)}
  ssao.bias: {type: float, unit: length, default: 0.025, min: 0.0, max: 1.0e6, description: depth bias against self-occlusion (scene units)}
  ssao.noise_size: {type: int, default: 4, min: 1, max: 16, description: rotation noise tile (texels)}
  ssao.blur_size: {type: int, default: 4, min: 1, max: 16, description: box filter width (match the noise)}
  ssao.seed: {type: int, default: 7, min: 0, max: 1000000}
resources:
  ssao_kernel: {type: buffer, generator: ssao_kernel, count: "${ssao.samples}", seed: "${ssao.seed}", usage: uniform}
  ssao_noise: {type: texture, generator: noise, size: "${ssao.noise_size}", seed: "${ssao.seed + 1}"}
