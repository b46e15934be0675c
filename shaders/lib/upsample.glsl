// Depth-aware upsampling of a lower-resolution AO texture: the four nearest AO texels, weighted
// bilinearly and by how close their depth is to this pixel's, so occlusion does not bleed across
// silhouettes. At full resolution it is a plain texel fetch.
#ifndef RGRAPH_UPSAMPLE_GLSL
#define RGRAPH_UPSAMPLE_GLSL
#include "lib/gbuffer_position.glsl"

float ao_upsample(sampler2D ao, sampler2D position, ivec2 px, float depth) {
    ivec2 lo = textureSize(ao, 0);
    ivec2 hi = textureSize(position, 0);
    if (lo == hi) return texelFetch(ao, px, 0).r;
    vec2 scale = vec2(lo) / vec2(hi);
    vec2 f = (vec2(px) + 0.5) * scale - 0.5;
    ivec2 base = ivec2(floor(f));
    vec2 t = f - vec2(base);
    float sum = 0.0, wsum = 0.0;
    for (int j = 0; j < 2; ++j) {
        for (int i = 0; i < 2; ++i) {
            ivec2 q = clamp(base + ivec2(i, j), ivec2(0), lo - 1);
            ivec2 src = clamp(ivec2((vec2(q) + 0.5) / scale), ivec2(0), hi - 1);
            float zq = load_depth(position, src);
            float wb = (i == 0 ? 1.0 - t.x : t.x) * (j == 0 ? 1.0 - t.y : t.y);
            float rel = abs(zq - depth) / max(depth, 1e-4);
            float wd = zq > 0.0 ? 1.0 / (1e-3 + 50.0 * rel) : 0.0;
            float w = wb * wd;
            sum += w * texelFetch(ao, q, 0).r;
            wsum += w;
        }
    }
    if (wsum > 1e-12) return sum / wsum;
    return texelFetch(ao, clamp(ivec2(f + 0.5), ivec2(0), lo - 1), 0).r;
}

#endif
