#version 430 core
// Temporal anti-aliasing, resolved: this frame's jittered image blended into last frame's result.
// Where this pixel's surface was last frame comes from its position (the G-buffer's, whatever holds it:
// lib/gbuffer_position.glsl): the point the jittered projection saw through the pixel, taken to world
// space and projected by last frame's unjittered view_proj; this frame's
// own jitter is taken out of the pixel's position, so a still camera reads last frame at the same pixel and
// the frames average the jitter offsets (a box-filtered supersample). Last frame's colour is clamped to the
// 3x3 neighbourhood of this frame's (TAA_CLAMP: ghosting traded for flicker), and the blend weight is
// 1 / (frame + 1) until it reaches u_alpha: the first frames are an exact running mean.
// A compute pass (one invocation a pixel): on a datacenter GPU the same work as a fullscreen fragment
// pass cost 0.98 ms at 1920x1080 on an H200 (docs/results/gpu_textures/).
#include "lib/frame.glsl"
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
uniform sampler2D u_current;
uniform sampler2D u_history;
uniform sampler2D u_position;
#include "lib/gbuffer_position.glsl"
#ifdef HAS_U_VELOCITY
uniform sampler2D u_velocity;   // the G-buffer's screen motion (taa.motion: velocity)
#endif
uniform float u_alpha;
layout(TAA_FORMAT) uniform writeonly image2D u_out;  // the history's format (taa.format)

vec2 previous_uv(ivec2 p) {
    vec2 uv = (vec2(p) + 0.5) * u_viewport.zw;  // the output's size: the pass runs over it
    vec2 ndc = uv * 2.0 - 1.0;
    vec4 pos = load_position(u_position, p);
    bool background = !(pos.w > 0.0);  // at the far plane: a direction (w = 0), which moves only as the camera turns
#ifdef HAS_U_VELOCITY
    if (!background) return uv + texelFetch(u_velocity, p, 0).xy;  // the G-buffer's motion (the sky has none written)
#endif
    vec4 view = u_inv_proj * vec4(ndc, 1.0, 1.0);
    vec4 world = u_inv_view * (background ? vec4(view.xyz, 0.0) : vec4(pos.xyz, 1.0));
    vec4 prev = u_prev_view_proj * world;
    vec2 moved = prev.w > 0.0 ? prev.xy / prev.w - (ndc - u_jitter.zw) : vec2(0.0);
    return uv + 0.5 * moved;
}

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, imageSize(u_out)))) return;
    vec4 current = texelFetch(u_current, p, 0);
    vec2 uv = previous_uv(p);
    vec4 history = texture(u_history, uv);
#if TAA_CLAMP
    vec4 lo = current, hi = current;
    ivec2 last = textureSize(u_current, 0) - 1;
    for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x) {
            vec4 c = texelFetch(u_current, clamp(p + ivec2(x, y), ivec2(0), last), 0);
            lo = min(lo, c);
            hi = max(hi, c);
        }
    history = clamp(history, lo, hi);
#endif
    float alpha = max(u_alpha, 1.0 / float(u_counts.y + 1));
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) alpha = 1.0;  // nothing there last frame
    imageStore(u_out, p, mix(history, current, alpha));
}
