#version 430 core
// One level of a mip chain from the one above: the box average of its 2x2 texels (a level of a
// power-of-two texture; a side already 1 texel long repeats it), read through a one-level view of the
// same texture.
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
uniform sampler2D u_src;
layout(rgba16f) uniform writeonly image2D u_dst;
void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, imageSize(u_dst)))) return;
    ivec2 last = textureSize(u_src, U_SRC_MIP) - 1;  // a side of 1 texel averages that texel with itself
    vec4 s = vec4(0.0);
    for (int i = 0; i < 4; ++i) s += texelFetch(u_src, min(2 * p + ivec2(i & 1, i >> 1), last), U_SRC_MIP);
    imageStore(u_dst, p, s * 0.25);
}
