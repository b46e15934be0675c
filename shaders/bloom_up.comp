#version 430 core
// One level of the bloom pyramid's way up: this level of the downsample chain plus the level below
// (the sum of every smaller level) upsampled through a 3x3 tent (weights 1 2 1 / 2 4 2 / 1 2 1, / 16) of
// u_radius texels of this level. The tent's weights sum to 1 and bilinear taps at a regular spacing
// partition unity, so the upsample keeps the light it is given: level m ends holding the light of every
// level from m down, each blurred wider (Jimenez 2014).
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
uniform sampler2D u_low;    // the level below, one level: U_LOW_MIP
uniform sampler2D u_level;  // this level of the downsample chain: U_LEVEL_MIP
layout(rgba16f) uniform writeonly image2D u_dst;
uniform float u_radius;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(u_dst);
    if (any(greaterThanEqual(p, size))) return;
    vec2 uv = (vec2(p) + 0.5) / vec2(size);
    vec2 d = u_radius / vec2(size);
    float lod = float(U_LOW_MIP);
#define LOW(x, y) textureLod(u_low, uv + vec2(x, y) * d, lod).rgb
    vec3 tent = (LOW(-1, 1) + LOW(1, 1) + LOW(-1, -1) + LOW(1, -1)
                 + 2.0 * (LOW(0, 1) + LOW(-1, 0) + LOW(1, 0) + LOW(0, -1)) + 4.0 * LOW(0, 0)) / 16.0;
    vec3 here = texelFetch(u_level, p, U_LEVEL_MIP).rgb;
    imageStore(u_dst, p, vec4(min(here + tent, vec3(HDR_MAX)), 1.0));
}
