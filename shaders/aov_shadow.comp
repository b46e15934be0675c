#version 430 core
// AOV helper in compute (pipelines/fragments/aov_compute.yaml): what aov_shadow.frag writes, stored.
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
#include "lib/aov_shadow.glsl"
layout(r16f) uniform writeonly image2D u_out;
void main() {
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(px, imageSize(u_out)))) return;
    imageStore(u_out, px, vec4(aov_shadow(px)));
}
