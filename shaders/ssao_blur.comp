#version 430 core
// The box blur as a compute pass.
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
uniform sampler2D u_ao_raw;
#include "lib/box_blur.glsl"
layout(r16f) uniform writeonly image2D u_out;
void main() {
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(px, imageSize(u_out)))) return;
    imageStore(u_out, px, vec4(ssao_blur_at(u_ao_raw, px)));
}
