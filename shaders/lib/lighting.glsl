// Light evaluation shared by composition passes. View space throughout.
// Point lights: irradiance = colour * intensity / max(d^2, 1e-4) * window(d / radius), with the
// windowed falloff window(x) = saturate(1 - x^4)^2 (Karis 2013); directional: colour * intensity.
#ifndef RGRAPH_LIGHTING_GLSL
#define RGRAPH_LIGHTING_GLSL

const float PI = 3.14159265358979;

// How visible the light arriving along L is at this pixel; DSSAO's composition overrides it with the
// per-pixel directional visibility, everything else leaves every light fully visible.
#ifndef LIGHT_VISIBILITY
#define LIGHT_VISIBILITY(L) 1.0
#endif
// How much of light i reaches P unblocked: the shadow maps' verdict where the composition has them.
#ifndef LIGHT_SHADOW
#define LIGHT_SHADOW(i) 1.0
#endif
const float MIN_LIGHT_DIST2 = 1e-4;   // 1 cm: a light on the surface stays finite

float light_window(float dist, float radius) {
    float x = dist / max(radius, 1e-6);
    float w = clamp(1.0 - x * x * x * x, 0.0, 1.0);
    return w * w;
}

// Irradiance (rgb) arriving at P from light i, and L, the unit direction towards the light
// (L is zero when the light sits on P, so every n.l term vanishes instead of going NaN).
vec3 light_incident(int i, vec3 P, out vec3 L) {
    Light li = u_lights[i];
    vec3 color = li.color_intensity.rgb * li.color_intensity.w;
    if (li.position_type.w > 0.5) {
        L = -li.direction_radius.xyz;
        return color;
    }
    vec3 d = li.position_type.xyz - P;
    float dist2 = max(dot(d, d), MIN_LIGHT_DIST2);
    float inv = inversesqrt(dist2);
    L = d * inv;
    return color * (light_window(dist2 * inv, li.direction_radius.w) / dist2);
}

vec3 lambert_direct(vec3 P, vec3 N, vec3 albedo) {
    vec3 sum = vec3(0.0);
    for (int i = 0; i < u_counts.x; ++i) {
        vec3 L;
        vec3 E = light_incident(i, P, L);
        float NoL = clamp(dot(N, L), 0.0, 1.0);
        if (NoL <= 0.0) continue;
        sum += E * (NoL * LIGHT_VISIBILITY(L) * LIGHT_SHADOW(i));
    }
    return albedo * (1.0 / PI) * sum;
}

#endif
