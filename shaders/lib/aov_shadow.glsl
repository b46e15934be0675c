#ifndef RGRAPH_AOV_SHADOW_GLSL
#define RGRAPH_AOV_SHADOW_GLSL
// The shadow AOV (aov_shadow.frag / .comp): one light's shadow-map visibility at a pixel (1 lit, 0
// shadowed; 1 on the background), looked up exactly as the composition does (lib/shadows.glsl).
// u_light < 0: the first light that casts shadows.
#include "lib/frame.glsl"
#include "lib/shadows.glsl"
uniform sampler2D u_position;
#include "lib/gbuffer_position.glsl"
uniform sampler2D u_normal;
uniform int u_light;

float aov_shadow(ivec2 px) {
    vec4 pos = load_position(u_position, px);
    int light = u_light;
    for (int i = 0; light < 0 && i < u_counts.x; ++i)
        if (u_lights[i].views.z != 0) light = i;
    if (!(pos.w > 0.0) || light < 0 || light >= u_counts.x) return 1.0;
    vec3 n = texelFetch(u_normal, px, 0).xyz;
    vec3 N = n * inversesqrt(max(dot(n, n), 1e-12));
    return shadow_visibility(light, pos.xyz, N);
}
#endif
