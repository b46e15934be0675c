#version 430 core
// One level of the Hi-Z pyramid from the level above: the nearest depth of the texels it covers (2x2, and
// the third row or column a level of odd size leaves to its last texel), so a cell never claims to be
// farther than anything inside it.
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
uniform sampler2D u_src;  // one level: U_SRC_MIP
layout(r32f) uniform writeonly image2D u_dst;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ivec2 dst = imageSize(u_dst);
    if (any(greaterThanEqual(p, dst))) return;
    ivec2 src = textureSize(u_src, U_SRC_MIP);
    ivec2 last = src - 1;
    ivec2 extra = ivec2(p.x == dst.x - 1 && (src.x & 1) == 1 ? 1 : 0, p.y == dst.y - 1 && (src.y & 1) == 1 ? 1 : 0);
    float nearest = 1e30;
    for (int y = 0; y <= 1 + extra.y; ++y)
        for (int x = 0; x <= 1 + extra.x; ++x)
            nearest = min(nearest, texelFetch(u_src, min(2 * p + ivec2(x, y), last), U_SRC_MIP).r);
    imageStore(u_dst, p, vec4(nearest));
}
