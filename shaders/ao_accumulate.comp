#version 430 core
// Temporal accumulation of the raw AO (ssao.filter: temporal), reprojected. Each frame SSAO takes the
// next rotation of the noise tile and the next strided slice of its kernel (lib/ssao.glsl,
// SSAO_TEMPORAL); this pass blends that frame's raw AO into a history kept at the AO's resolution.
// Where this texel's surface point was last frame comes from its position (last frame's view_proj, as
// TAA reprojects): last frame's four nearest history texels are weighted bilinearly, and only those
// whose stored linear depth is the point's own last-frame depth (within AO_DEPTH_TOLERANCE, relative)
// count, so a surface revealed by the motion takes no occlusion from the one that hid it. With no
// such texel (the first frame, off screen, a disocclusion) the texel starts from this frame's raw AO
// box-blurred (what ssao.filter: blur shows), and each texel counts its own frames: the blend weight
// is 1 / frames until it reaches u_alpha, so a still camera's first frames are an exact running mean.
// The history packs (AO, linear depth | frames) as rg32ui: AO and depth stay float32 (an fp16 AO sticks
// away from the mean at small weights; an fp16 depth overflows at 65504 scene units) and the frame count
// takes the depth's low 8 mantissa bits (a relative depth error below 3e-5).
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
#include "lib/frame.glsl"
#include "lib/gbuffer_position.glsl"
#include "lib/velocity.glsl"
#include "lib/box_blur.glsl"
uniform sampler2D u_ao_raw;    // this frame's AO (the AO's resolution)
uniform sampler2D u_position;  // the G-buffer position (full resolution)
uniform usampler2D u_history;  // last frame's packed history (the AO's resolution)
uniform float u_alpha;
layout(r16f) uniform writeonly image2D u_out;            // what the composition reads
layout(rg32ui) uniform writeonly uimage2D u_history_out;  // this frame's packed history
#ifndef AO_DEPTH_TOLERANCE
#define AO_DEPTH_TOLERANCE 0.02
#endif
const uint FRAME_BITS = 0xFFu;

// last frame's linear depth of a point from its clip position there (rows 2 and 3 of the inverse
// projection: independent of the jitter and of x, y, as in linear_depth)
float previous_depth(vec4 prev_clip) {
    float z = u_inv_proj[2][2] * prev_clip.z + u_inv_proj[3][2] * prev_clip.w;
    float w = u_inv_proj[2][3] * prev_clip.z + u_inv_proj[3][3] * prev_clip.w;
    return w != 0.0 ? -z / w : 0.0;
}

// last frame's (AO, frames) at uv from the texels that saw this surface; frames = 0: none did
vec2 reprojected_history(vec2 uv, float expected) {
    ivec2 size = textureSize(u_history, 0);
    vec2 t = uv * vec2(size) - 0.5;
    ivec2 base = ivec2(floor(t));
    vec2 f = t - vec2(base);
    vec3 sum = vec3(0.0);  // weighted AO, weighted frames, weight
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
            ivec2 q = base + ivec2(i, j);
            if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
            uvec2 h = texelFetch(u_history, q, 0).xy;
            float depth = uintBitsToFloat(h.y & ~FRAME_BITS);
            float frames = float(h.y & FRAME_BITS);
            bool same = frames > 0.0 && abs(depth - expected) <= AO_DEPTH_TOLERANCE * expected;
            float w = (i == 0 ? 1.0 - f.x : f.x) * (j == 0 ? 1.0 - f.y : f.y);
            if (same && w > 0.0) sum += vec3(w * uintBitsToFloat(h.x), w * frames, w);
        }
    return sum.z > 1e-3 ? vec2(sum.x / sum.z, floor(sum.y / sum.z + 0.5)) : vec2(1.0, 0.0);
}

void store(ivec2 p, float ao, float depth, uint frames) {
    imageStore(u_out, p, vec4(ao));
    uint packed_depth = (floatBitsToUint(depth) & ~FRAME_BITS) | min(frames, FRAME_BITS);
    imageStore(u_history_out, p, uvec4(floatBitsToUint(ao), packed_depth, 0u, 0u));
}

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, imageSize(u_out)))) return;
    ivec2 full = textureSize(u_position, 0);
    ivec2 src = ao_source_pixel_of(p, full);
    vec4 P = load_position(u_position, src);
    float raw = texelFetch(u_ao_raw, p, 0).r;
    if (!(P.w > 0.0)) {  // background: SSAO's 1, and nothing for next frame to reuse
        store(p, raw, 0.0, 0u);
        return;
    }
    // the texel's own centre moved by its point's motion: a still camera reads exactly this texel (no
    // bilinear spread, whatever the AO's scale)
    vec2 uv = (vec2(p) + 0.5) / vec2(imageSize(u_out)) + gbuffer_velocity(P.xyz);
    vec4 prev_clip = u_prev_view_proj * (u_inv_view * vec4(P.xyz, 1.0));
    bool was_on_screen = u_counts.y > 0 && prev_clip.w > 0.0 && all(greaterThanEqual(uv, vec2(0.0))) && all(lessThanEqual(uv, vec2(1.0)));
    vec2 history = was_on_screen ? reprojected_history(uv, previous_depth(prev_clip)) : vec2(1.0, 0.0);
    if (history.y < 1.0) {  // nothing seen here last frame: start from the blurred raw AO
        store(p, box_blur1(u_ao_raw, p), P.w, 1u);
        return;
    }
    float frames = history.y + 1.0;
    float ao = mix(history.x, raw, max(u_alpha, 1.0 / frames));
    store(p, clamp(ao, 0.0, 1.0), P.w, uint(min(frames, float(FRAME_BITS))));
}
