#ifndef RGRAPH_VELOCITY_GLSL
#define RGRAPH_VELOCITY_GLSL
// Where a surface point was on screen last frame minus where it is now, in uv units, from last frame's
// unjittered view_proj (a still scene: the camera's motion; objects do not move between frames). This
// frame's jitter is taken out, so a still camera gives exactly 0: TAA reads last frame at uv + velocity
// (pipelines/taa.yaml, taa.motion: velocity). Written by the G-buffer passes (lib/gbuffer_out.glsl) and
// the compute visibility resolve.
#include "lib/frame.glsl"

vec2 gbuffer_velocity(vec3 view_pos) {
    vec4 prev = u_prev_view_proj * (u_inv_view * vec4(view_pos, 1.0));
    vec4 now = u_proj * vec4(view_pos, 1.0);
    if (!(prev.w > 0.0) || !(now.w > 0.0)) return vec2(0.0);
    return 0.5 * (prev.xy / prev.w - (now.xy / now.w - u_jitter.zw));
}
#endif
