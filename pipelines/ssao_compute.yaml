# The same SSAO as pipelines/ssao.yaml, with the occlusion and the blur as compute passes
# (the same GLSL functions, one invocation per AO texel). On NVIDIA's datacenter GPUs a 64-tap
# screen pass runs many times faster as compute than as fragment shading.
version: 1
extends: ssao.yaml
name: ssao_compute
description: ssao with the occlusion and blur passes as compute shaders.

passes:
  ssao:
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
