#version 430 core
// SSAO over the deinterleaved depth (ssao.deinterleave): one invocation a pixel, grouped by layer (the
// work group's z), so a group's pixels share the kernel rotation and their samples fetch neighbouring
// texels of one layer. The same ssao_at() as the other passes; only where a sample's depth comes from
// differs (lib/ssao.glsl, SSAO_DEINTERLEAVED).
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
#include "lib/ssao.glsl"
layout(r16f) uniform writeonly image2D u_out;
void main() {
    g_ssao_layer = int(gl_WorkGroupID.z);
    ivec2 px = ivec2(gl_GlobalInvocationID.xy) * SSAO_NOISE + ivec2(g_ssao_layer % SSAO_NOISE, g_ssao_layer / SSAO_NOISE);
    if (any(greaterThanEqual(px, imageSize(u_out)))) return;
    imageStore(u_out, px, vec4(ssao_at(px)));
}
