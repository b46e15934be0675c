#version 430 core
// 4x4 box blur over the noise tile (offsets -2..1), edges clamped.
uniform sampler2D ssao_input;
layout(location = 0) out float result;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    ivec2 last = textureSize(ssao_input, 0) - 1;
    float sum = 0.0;
    for (int y = -2; y < 2; ++y)
        for (int x = -2; x < 2; ++x)
            sum += texelFetch(ssao_input, clamp(p + ivec2(x, y), ivec2(0), last), 0).r;
    result = sum / 16.0;
}
