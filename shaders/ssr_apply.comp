#version 430 core
// Adds the reflections to the lit image in place (image load/store; the compute twin of ssr_apply.frag),
// in place of the ambient specular they replace (lib/ssr_apply.glsl).
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
#include "lib/ssr_apply.glsl"
layout(HDR_IMAGE_FORMAT) uniform image2D u_lit;
void main() {
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(px, imageSize(u_lit)))) return;
    vec4 c = imageLoad(u_lit, px);
    imageStore(u_lit, px, vec4(clamp(c.rgb + ssr_change(px), vec3(0.0), vec3(HDR_MAX)), c.a));
}
