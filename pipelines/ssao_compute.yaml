# The same SSAO as pipelines/ssao.yaml, with the occlusion and the blur as compute passes
# (the same GLSL functions, one invocation per AO texel). On NVIDIA's datacenter GPUs a 64-tap
# screen pass runs many times faster as compute than as fragment shading.
version: 1
extends: ssao.yaml
name: ssao_compute
description: ssao with the occlusion and blur passes as compute shaders.

params:
  ssao.deinterleave:
    type: bool
    default: false
    tune: true
    description: "full-resolution AO over a deinterleaved depth (noise_size^2 layers, one kernel rotation each: cache-coherent fetches); rgraph tune picks it per device"

resources:
  ssao_depth_layers: {type: texture, format: r32f, dimension: 2d_array, layers: "${ssao.noise_size * ssao.noise_size}",
                      size: ["${ceil(output.width / ssao.noise_size)}", "${ceil(output.height / ssao.noise_size)}"],
                      description: "the linear depth, one layer per noise offset (ssao.deinterleave only)"}

passes:
  ssao_deinterleave:
    kind: compute
    description: "ssao.deinterleave: the linear depth split into one layer per noise offset"
    when: &deinterleaved "ssao.enabled and scene.occluders > 0 and ssao.deinterleave and ssao.scale == 1.0"
    compute: ssao_deinterleave.comp
    defines: {SSAO_NOISE: "${ssao.noise_size}"}
    buffers: {Frame: frame}
    samplers: {u_position: "${'depth' if gbuffer.position_format == 'depth' else 'gbuf_position'}"}
    images: {u_layers: {image: ssao_depth_layers, access: write}}
    dispatch: {groups: ["${ceil(output.width / ssao.noise_size / 8)}", "${ceil(output.height / ssao.noise_size / 8)}",
                        "${ssao.noise_size * ssao.noise_size}"], local_size: [8, 8]}
  ssao_deinterleaved:
    kind: compute
    description: "ssao.deinterleave: the occlusion of each pixel from its layer, a work group a layer"
    when: *deinterleaved
    compute: ssao_deinterleaved.comp
    defines:
      SSAO_SAMPLES: "${ssao.samples}"
      SSAO_RADIUS: "${float(ssao.radius)}"
      SSAO_BIAS: "${float(ssao.bias)}"
      AO_SCALE: 1.0
      SSAO_DEINTERLEAVED: 1
      SSAO_NOISE: "${ssao.noise_size}"
      SSAO_TEMPORAL: "${ssao.filter == 'temporal'}"
      SSAO_SLICES: "${ssao.slices}"
    buffers: {Frame: frame, Kernel: ssao_kernel}
    samplers:
      u_position: "${'depth' if gbuffer.position_format == 'depth' else 'gbuf_position'}"
      u_normal: gbuf_normal
      u_noise: {texture: ssao_noise, filter: nearest, wrap: repeat}
      u_depth_layers: ssao_depth_layers
    images: {u_out: {image: ao_raw, access: write}}
    dispatch: {groups: ["${ceil(output.width / ssao.noise_size / 8)}", "${ceil(output.height / ssao.noise_size / 8)}",
                        "${ssao.noise_size * ssao.noise_size}"], local_size: [8, 8]}
  ssao:
    when: "ssao.enabled and scene.occluders > 0 and not (ssao.deinterleave and ssao.scale == 1.0)"
    kind: compute
    fragment: null
    color: null
    compute: ssao.comp
    images: {u_out: {image: ao_raw, access: write}}
    dispatch: {over: ao_raw, local_size: [8, 8]}
  ssao_blur:
    kind: compute
    fragment: null
    color: null
    compute: ssao_blur.comp
    images: {u_out: {image: ao, access: write}}
    dispatch: {over: ao, local_size: [8, 8]}
  ao_accumulate:
    kind: compute
    fragment: null
    color: null
    compute: ao_accumulate.comp
    images:
      u_out: {image: ao, access: write}
      u_history_out: {image: ao_history, access: write}
    dispatch: {over: ao, local_size: [8, 8]}
