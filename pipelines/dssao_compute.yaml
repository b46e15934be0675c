# DSSAO with the occlusion and blur passes as compute shaders (same GLSL functions).
version: 1
extends: dssao.yaml
name: dssao_compute
description: dssao with compute passes.

passes:
  dssao:
    kind: compute
    fragment: null
    color: null
    compute: dssao.comp
    images:
      u_visibility_out: {image: visibility_raw, access: write}
      u_bounce_out: {image: bounce_raw, access: write}
    dispatch: {over: visibility_raw, local_size: [8, 8]}
  dssao_blur:
    kind: compute
    fragment: null
    color: null
    compute: dssao_blur.comp
    images:
      u_visibility_out: {image: visibility, access: write}
      u_bounce_out: {image: bounce, access: write}
    dispatch: {over: visibility, local_size: [8, 8]}
