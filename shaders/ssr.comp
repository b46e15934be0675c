#version 430 core
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
#include "lib/ssr.glsl"
layout(rgba16f) uniform writeonly image2D u_out;
#ifdef HAS_U_STEPS
layout(r32f) uniform writeonly image2D u_steps;   // march steps at each pixel (the ssr_steps AOV, when asked)
#endif
void main() {
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(px, imageSize(u_out)))) return;
    imageStore(u_out, px, ssr_at(px));
#ifdef HAS_U_STEPS
    imageStore(u_steps, px, vec4(float(g_ssr_steps)));
#endif
}
