#version 430 core
// Adds the reflections to the lit image in place (image load/store; the compute twin of ssr_apply.frag):
// where a ray hit (weight r.a) the reflection replaces that share of the composition's ambient specular.
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
uniform sampler2D u_reflection;
#ifdef HAS_U_AMBIENT_SPECULAR
uniform sampler2D u_ambient_specular;
#endif
layout(HDR_IMAGE_FORMAT) uniform image2D u_lit;
void main() {
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(px, imageSize(u_lit)))) return;
    vec4 r = texelFetch(u_reflection, px, 0);
    vec3 change = min(max(r.rgb, vec3(0.0)), vec3(HDR_MAX));
#ifdef HAS_U_AMBIENT_SPECULAR
    change -= clamp(r.a, 0.0, 1.0) * max(texelFetch(u_ambient_specular, px, 0).rgb, vec3(0.0));
#endif
    vec4 c = imageLoad(u_lit, px);
    imageStore(u_lit, px, vec4(clamp(c.rgb + change, vec3(0.0), vec3(HDR_MAX)), c.a));
}
