#version 430 core
// SSAO as a compute pass: the same ssao_at() as the fragment pass, one invocation per AO texel.
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
#include "lib/ssao.glsl"
layout(r16f) uniform writeonly image2D u_out;
void main() {
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(px, imageSize(u_out)))) return;
    imageStore(u_out, px, vec4(ssao_at(ao_source_pixel(px))));
}
