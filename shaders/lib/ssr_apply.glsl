#ifndef RGRAPH_SSR_APPLY_GLSL
#define RGRAPH_SSR_APPLY_GLSL
// What SSR changes in a lit pixel (shared by ssr_apply.frag and ssr_apply.comp): the reflection it adds,
// less the share of the composition's ambient specular the hit replaces (weight r.a; the hit object hides
// the ambient's / environment's mirror image there). The SSR pass already bounded both, knowing the lit value.
uniform sampler2D u_reflection;
#ifdef HAS_U_AMBIENT_SPECULAR
uniform sampler2D u_ambient_specular;
#endif

vec3 ssr_change(ivec2 px) {
    vec4 r = texelFetch(u_reflection, px, 0);
    vec3 change = min(max(r.rgb, vec3(0.0)), vec3(HDR_MAX));
#ifdef HAS_U_AMBIENT_SPECULAR
    change -= clamp(r.a, 0.0, 1.0) * max(texelFetch(u_ambient_specular, px, 0).rgb, vec3(0.0));
#endif
    return change;
}
#endif
