#version 430 core
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
#include "lib/dssao.glsl"
layout(rgba16f) uniform writeonly image2D u_visibility_out;
layout(rgba16f) uniform writeonly image2D u_bounce_out;
void main() {
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(px, imageSize(u_visibility_out)))) return;
    vec4 vis;
    vec3 bounce;
    dssao_at(px, vis, bounce);
    imageStore(u_visibility_out, px, vis);
    imageStore(u_bounce_out, px, vec4(bounce, 1.0));
}
