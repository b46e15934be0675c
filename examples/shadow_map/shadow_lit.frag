#version 430 core
// Forward Lambert with the sun's shadow looked up in a shadow map rendered from the sun's camera.
// The Frame block gives the sun's light view (u_lights[u_sun].views.x indexes u_light_views): the
// matrix from this camera's view space into the sun's clip space and the world size of its extent.
#include "lib/frame.glsl"
#include "lib/objects.glsl"
#include "lib/lighting.glsl"

in vec3 v_view_pos;
in vec3 v_view_normal;
in vec2 v_uv;
flat in uint v_object;

uniform sampler2DShadow u_shadow_map;  // compare: less_equal -> 1 where the surface is nearest the sun
uniform int u_sun;                      // the sun's index in u_lights
uniform int u_pcf;                      // PCF width, texels (odd)
uniform float u_normal_bias;            // lookup offset along the normal, in shadow-map texels

layout(location = 0) out vec4 o_color;
layout(location = 1) out float o_visibility;

float sun_visibility(vec3 P, vec3 N, Light sun) {
    int v = sun.views.x;
    if (v < 0) return 1.0;  // no pass rendered from the sun: nothing to look up
    LightView lv = u_light_views[v];
    vec2 texels = vec2(textureSize(u_shadow_map, 0));
    float texel_world = max(lv.params.x / texels.x, lv.params.y / texels.y);
    // Offset along the normal, more where the sun grazes the surface (where acne starts).
    float cos_t = clamp(dot(N, -sun.direction_radius.xyz), 0.0, 1.0);
    vec3 Pb = P + N * (u_normal_bias * texel_world * sqrt(max(1.0 - cos_t * cos_t, 0.0)));
    vec4 clip = lv.view_proj * vec4(Pb, 1.0);
    vec3 uvz = clip.xyz / clip.w * 0.5 + 0.5;
    if (any(lessThan(uvz, vec3(0.0))) || any(greaterThan(uvz, vec3(1.0)))) return 1.0;  // outside: lit
    int r = u_pcf / 2;
    float sum = 0.0;
    for (int y = -r; y <= r; ++y)
        for (int x = -r; x <= r; ++x)
            sum += texture(u_shadow_map, vec3(uvz.xy + vec2(x, y) / texels, uvz.z));
    return sum / float((2 * r + 1) * (2 * r + 1));
}

void main() {
    vec3 N = normalize(gl_FrontFacing ? v_view_normal : -v_view_normal);
    vec3 P = v_view_pos;
    vec3 albedo = objects[v_object].albedo_id.rgb;
    vec3 sum = vec3(0.0);
    float vis = 1.0;
    for (int i = 0; i < u_counts.x; ++i) {
        vec3 L;
        vec3 E = light_incident(i, P, L);
        float ndl = clamp(dot(N, L), 0.0, 1.0);
        if (i == u_sun) {
            vis = ndl > 0.0 ? sun_visibility(P, N, u_lights[i]) : 0.0;
            ndl *= vis;
        }
        sum += E * ndl;
    }
    o_color = vec4(albedo * (1.0 / PI) * sum + albedo * u_ambient.rgb, 1.0);
    o_visibility = vis;
}
