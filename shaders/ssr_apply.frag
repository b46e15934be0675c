#version 430 core
// Adds the reflections to the lit image (additive blending into it: it does not sample it). Where a
// ray hit (weight r.a), the reflection takes the place of that share of the ambient specular the
// composition added: the hit object hides the ambient's / environment's mirror image there.
uniform sampler2D u_reflection;
#ifdef HAS_U_AMBIENT_SPECULAR
uniform sampler2D u_ambient_specular;
#endif
layout(location = 0) out vec4 o_color;
void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    vec4 r = texelFetch(u_reflection, px, 0);
    vec3 change = min(max(r.rgb, vec3(0.0)), vec3(HDR_MAX));
#ifdef HAS_U_AMBIENT_SPECULAR
    change -= clamp(r.a, 0.0, 1.0) * max(texelFetch(u_ambient_specular, px, 0).rgb, vec3(0.0));
#endif
    o_color = vec4(change, 0.0);
}
