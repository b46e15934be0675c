// Temporal accumulation of the raw AO (ssao.filter: temporal), reprojected: shared by the compute pass
// (ao_accumulate.comp) and the fragment pass (ao_accumulate.frag). Each frame SSAO takes the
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
#ifndef RGRAPH_AO_ACCUMULATE_GLSL
#define RGRAPH_AO_ACCUMULATE_GLSL
#include "lib/frame.glsl"
#include "lib/gbuffer_position.glsl"
#include "lib/velocity.glsl"
#include "lib/box_blur.glsl"
uniform sampler2D u_ao_raw;    // this frame's AO (the AO's resolution)
uniform sampler2D u_position;  // the G-buffer position (full resolution)
uniform usampler2D u_history;  // last frame's packed history (the AO's resolution)
uniform float u_alpha;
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
    // weights in 1/256 steps, as texture units filter: a still camera's reprojection, off its texel's
    // centre only by rounding, weighs that texel alone
    t = floor(t * 256.0 + 0.5) / 256.0;
    ivec2 base = ivec2(floor(t));
    vec2 f = t - vec2(base);
    vec3 sum = vec3(0.0);  // weighted AO, weighted frames, weight
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
            float w = (i == 0 ? 1.0 - f.x : f.x) * (j == 0 ? 1.0 - f.y : f.y);
            ivec2 q = base + ivec2(i, j);
            // a still camera lands on texel centres: one texel of weight 1, the others not fetched
            if (!(w > 0.0) || any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
            uvec2 h = texelFetch(u_history, q, 0).xy;
            float depth = uintBitsToFloat(h.y & ~FRAME_BITS);
            float frames = float(h.y & FRAME_BITS);
            if (frames > 0.0 && abs(depth - expected) <= AO_DEPTH_TOLERANCE * expected)
                sum += vec3(w * uintBitsToFloat(h.x), w * frames, w);
        }
    return sum.z > 1e-3 ? vec2(sum.x / sum.z, floor(sum.y / sum.z + 0.5)) : vec2(1.0, 0.0);
}

// the history texel: AO, and the linear depth with the frame count in its low mantissa bits
uvec2 pack_history(float ao, float depth, uint frames) {
    return uvec2(floatBitsToUint(ao), (floatBitsToUint(depth) & ~FRAME_BITS) | min(frames, FRAME_BITS));
}

// AO texel p of an AO image of ao_size texels: this frame's AO, and its history texel
float ao_accumulate_at(ivec2 p, ivec2 ao_size, out uvec2 history_out) {
    ivec2 full = textureSize(u_position, 0);
    vec4 P = load_position(u_position, ao_source_pixel_of(p, full));
    float raw = texelFetch(u_ao_raw, p, 0).r;
    if (!(P.w > 0.0)) {  // background: SSAO's 1, and nothing for next frame to reuse
        history_out = pack_history(raw, 0.0, 0u);
        return raw;
    }
    // the texel's own centre moved by its point's motion: a still camera reads exactly this texel (no
    // bilinear spread, whatever the AO's scale)
    vec2 uv = (vec2(p) + 0.5) / vec2(ao_size) + gbuffer_velocity(P.xyz);
    vec4 prev_clip = u_prev_view_proj * (u_inv_view * vec4(P.xyz, 1.0));
    bool was_on_screen = u_counts.y > 0 && prev_clip.w > 0.0 && all(greaterThanEqual(uv, vec2(0.0))) && all(lessThanEqual(uv, vec2(1.0)));
    vec2 history = was_on_screen ? reprojected_history(uv, previous_depth(prev_clip)) : vec2(1.0, 0.0);
    if (history.y < 1.0) {  // nothing seen here last frame: start from the blurred raw AO
        float start = box_blur1(u_ao_raw, p);
        history_out = pack_history(start, P.w, 1u);
        return start;
    }
    float frames = history.y + 1.0;
    float ao = clamp(mix(history.x, raw, max(u_alpha, 1.0 / frames)), 0.0, 1.0);
    history_out = pack_history(ao, P.w, uint(min(frames, float(FRAME_BITS))));
    return ao;
}
#endif
