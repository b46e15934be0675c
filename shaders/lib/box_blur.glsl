// Box filter of AO_BLUR x AO_BLUR texels (offsets -B/2 .. B/2-1, so a 4x4 box cancels the 4x4 noise
// tile exactly); texels outside the image are clamped to the edge. The blur pass reads only the raw AO.
#ifndef RGRAPH_SSAO_BLUR_GLSL
#define RGRAPH_SSAO_BLUR_GLSL
float ssao_blur_at(sampler2D ao, ivec2 px) {
    ivec2 size = textureSize(ao, 0);
    float sum = 0.0;
    for (int y = -AO_BLUR / 2; y < AO_BLUR - AO_BLUR / 2; ++y)
        for (int x = -AO_BLUR / 2; x < AO_BLUR - AO_BLUR / 2; ++x)
            sum += texelFetch(ao, clamp(px + ivec2(x, y), ivec2(0), size - 1), 0).r;
    return sum / float(AO_BLUR * AO_BLUR);
}
#endif
