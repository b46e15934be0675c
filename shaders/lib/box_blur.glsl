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

float ssao_blur_at(sampler2D ao, ivec2 px) {
    return box_blur4(ao, px).r;
}
#endif
