#version 430 core
// AOV helper: one light's shadow-map visibility at every pixel (1 lit, 0 shadowed; 1 on the background),
// looked up exactly as the composition does (lib/shadows.glsl). u_light < 0: the first light that
// casts shadows.
#include "lib/frame.glsl"
#include "lib/shadows.glsl"
uniform sampler2D u_position;
#include "lib/gbuffer_position.glsl"
uniform sampler2D u_normal;
uniform int u_light;
layout(location = 0) out float o_visibility;
void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    vec4 pos = load_position(u_position, px);
    int light = u_light;
    for (int i = 0; light < 0 && i < u_counts.x; ++i)
        if (u_lights[i].views.z != 0) light = i;
    if (!(pos.w > 0.0) || light < 0 || light >= u_counts.x) { o_visibility = 1.0; return; }
    vec3 n = texelFetch(u_normal, px, 0).xyz;
    vec3 N = n * inversesqrt(max(dot(n, n), 1e-12));
    o_visibility = shadow_visibility(light, pos.xyz, N);
}
