#version 430 core
// AOV helper in compute (pipelines/fragments/aov_compute.yaml): what aov_position.frag writes, stored: the
// view-space position and linear depth, whatever the G-buffer's position format.
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
#include "lib/frame.glsl"
uniform sampler2D u_position;
#include "lib/gbuffer_position.glsl"
layout(rgba32f) uniform writeonly image2D u_out;
void main() {
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(px, imageSize(u_out)))) return;
    imageStore(u_out, px, load_position(u_position, px));
}
