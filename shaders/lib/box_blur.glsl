// Box filter of AO_BLUR x AO_BLUR texels (offsets -B/2 .. B/2-1, so a 4x4 box cancels the 4x4 noise
// tile exactly); texels outside the image are clamped to the edge. Blur passes read only their inputs.
#ifndef RGRAPH_BOX_BLUR_GLSL
#define RGRAPH_BOX_BLUR_GLSL
vec4 box_blur4(sampler2D src, ivec2 px) {
    ivec2 size = textureSize(src, 0);
    vec4 sum = vec4(0.0);
    for (int y = -AO_BLUR / 2; y < AO_BLUR - AO_BLUR / 2; ++y)
        for (int x = -AO_BLUR / 2; x < AO_BLUR - AO_BLUR / 2; ++x)
            sum += texelFetch(src, clamp(px + ivec2(x, y), ivec2(0), size - 1), 0);
    return sum / float(AO_BLUR * AO_BLUR);
}

// The same box over one channel, for an even AO_BLUR, from 2x2 textureGather quads: a quarter of the
// lookups (llvmpipe's are per lane). The sampler's clamp-to-edge wrap gives the clamped texels above.
float box_blur1(sampler2D src, ivec2 px) {
#if AO_BLUR % 2 == 0
    vec2 inv = 1.0 / vec2(textureSize(src, 0));
    float sum = 0.0;
    for (int y = -AO_BLUR / 2; y < AO_BLUR / 2; y += 2)
        for (int x = -AO_BLUR / 2; x < AO_BLUR / 2; x += 2) {
            vec4 q = textureGather(src, (vec2(px + ivec2(x, y)) + 1.0) * inv, 0);
            sum += (q.x + q.y) + (q.z + q.w);
        }
    return sum / float(AO_BLUR * AO_BLUR);
#else
    return box_blur4(src, px).r;
#endif
}

float ssao_blur_at(sampler2D ao, ivec2 px) {
    return box_blur1(ao, px);
}
#endif
