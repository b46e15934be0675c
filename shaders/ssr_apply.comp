#version 430 core
// Adds the reflections to the lit image in place (image load/store; the compute twin of ssr_apply.frag).
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
uniform sampler2D u_reflection;
layout(HDR_IMAGE_FORMAT) uniform image2D u_lit;
void main() {
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(px, imageSize(u_lit)))) return;
    vec3 r = min(max(texelFetch(u_reflection, px, 0).rgb, vec3(0.0)), vec3(HDR_MAX));
    vec4 c = imageLoad(u_lit, px);
    imageStore(u_lit, px, vec4(min(c.rgb + r, vec3(HDR_MAX)), c.a));
}
