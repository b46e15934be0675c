#version 430 core
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
uniform sampler2D u_visibility_raw;
uniform sampler2D u_bounce_raw;
#include "lib/box_blur.glsl"
layout(rgba16f) uniform writeonly image2D u_visibility_out;
layout(rgba16f) uniform writeonly image2D u_bounce_out;
void main() {
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(px, imageSize(u_visibility_out)))) return;
    imageStore(u_visibility_out, px, box_blur4(u_visibility_raw, px));
    imageStore(u_bounce_out, px, box_blur4(u_bounce_raw, px));
}
