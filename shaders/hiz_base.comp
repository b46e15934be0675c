#version 430 core
// Level 0 of the Hi-Z pyramid: each pixel's linear view depth (1e30 where there is no geometry, so a ray
// is always in front of the background).
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
#include "lib/frame.glsl"
#include "lib/gbuffer_position.glsl"
uniform sampler2D u_position;
layout(r32f) uniform writeonly image2D u_out;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, imageSize(u_out)))) return;
    float d = load_depth(u_position, p);
    imageStore(u_out, p, vec4(d > 0.0 ? d : 1e30));
}
