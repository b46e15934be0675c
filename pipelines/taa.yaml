# Temporal anti-aliasing on the deferred base (the resolve a compute pass: 0.054 ms at 1920x1080 on an H200,
# 0.98 as a fullscreen fragment pass; docs/temporal.md): the projection moves by a sub-pixel Halton(2, 3) offset
# each frame, and a resolve pass blends each frame into the last one's result, read as taa@prev (a
# history: kept across frames, 0 before the first). Converges over frames of one camera:
#   rgraph render taa default --frames 16 -o taa.exr
version: 1
extends: deferred
name: taa
description: deferred + TAA (Halton jitter, reprojection from the G-buffer position and last frame's view_proj, neighbourhood clamp)

frame: {jitter: halton, samples: "${taa.samples}"}

params:
  taa.samples: {type: int, default: 16, min: 1, max: 256, description: "jitter offsets before the sequence repeats"}
  taa.alpha: {type: float, default: 0.0625, min: 0.001, max: 1.0,
              description: "weight of each new frame once converged (1 / (frame + 1) before: an exact mean)"}
  taa.format: {type: enum, choices: [rgba32f, rgba16f], default: rgba32f, description: "the history's format"}
  taa.motion: {type: enum, choices: [velocity, position], default: velocity,
               description: "velocity: the G-buffer's velocity target (allocated only for this); position: reprojected from the G-buffer position"}
  taa.clamp: {type: bool, default: true,
              description: "clamp last frame's colour to this frame's 3x3 neighbourhood (less ghosting, some flicker)"}

resources:
  # float32: a small blend weight moves an fp16 history by less than its rounding step, so an rgba16f
  # history sticks up to ~1/(2 taa.alpha) steps away from the mean
  taa: {type: texture, format: "${taa.format}", history: true, description: "the anti-aliased image; last frame's is taa@prev"}

passes:
  taa_resolve:
    kind: compute
    description: this frame's jittered image into last frame's result (reprojected, clamped, blended)
    compute: taa_resolve.comp
    defines: {TAA_CLAMP: "${taa.clamp}", TAA_FORMAT: "${taa.format}"}
    buffers: {Frame: frame}
    samplers:
      u_current: {texture: hdr, local: true}
      u_history: {texture: taa@prev, filter: linear}
      u_position: "${'depth' if gbuffer.position_format == 'depth' else 'gbuf_position'}"
      u_velocity: {texture: gbuf_velocity, when: "taa.motion == 'velocity'"}
    uniforms: {u_alpha: "${taa.alpha}"}
    images: {u_out: {image: taa, access: write}}
    dispatch: {over: taa}

outputs:
  color: taa
