// Unreal's shading model (Karis 2013, "Real Shading in Unreal Engine 4"), as the practice gives it:
//   f(l, v) = diffuse + D(h) F(v, h) G(l, v, h) / (4 (n.l)(n.v))
//   D: GGX / Trowbridge-Reitz with alpha = roughness^2
//   G: Schlick G1(l) G1(v) with k = (roughness + 1)^2 / 8 (the analytic-light remapping)
//   F: Schlick with the spherical-Gaussian exponent, F0 = mix(0.04, albedo, metallic);
//      FRESNEL_SCHLICK_POW selects the plain (1 - v.h)^5 instead (the practice's note)
//   diffuse: Lambert, albedo * (1 - metallic) / pi
// Robust where the model is ill-conditioned, without changing it where it is well defined:
//   perceptual roughness floor (alpha never 0), n.v clamped away from 0, n.l / n.h / v.h saturated,
//   1 - (n.h)^2 computed as |n x h|^2, G / (4 n.l n.v) folded into one visibility term with no
//   division by n.l n.v, and a safe normalisation of v + l.
#ifndef RGRAPH_BRDF_GLSL
#define RGRAPH_BRDF_GLSL
#include "lib/lighting.glsl"
#include "lib/ambient_energy.glsl"

const float MIN_PERCEPTUAL_ROUGHNESS = 0.045;   // alpha >= 0.002: D stays finite in fp32
const float MIN_NOV = 1e-4;

vec3 safe_normalize(vec3 v, vec3 fallback) {
    float l2 = dot(v, v);
    return l2 > 1e-24 ? v * inversesqrt(l2) : fallback;
}

float D_GGX(vec3 N, vec3 H, float NoH, float alpha) {
    vec3 NxH = cross(N, H);
    float a2 = alpha * alpha;
    float k = dot(NxH, NxH) + NoH * NoH * a2;   // = (n.h)^2 (a^2 - 1) + 1, without cancellation
    return a2 / (PI * k * k);
}

// G(l, v, h) / (4 (n.l)(n.v)) with Schlick-GGX G1(x) = x / (x (1 - k) + k)
float V_SchlickGGX(float NoL, float NoV, float roughness) {
    float k = (roughness + 1.0) * (roughness + 1.0) * 0.125;
    return 0.25 / ((NoL * (1.0 - k) + k) * (NoV * (1.0 - k) + k));
}

vec3 F_Schlick(vec3 F0, float VoH) {
#if FRESNEL_SCHLICK_POW
    float m = 1.0 - VoH;
    float m2 = m * m;
    return F0 + (1.0 - F0) * (m2 * m2 * m);
#else
    return F0 + (1.0 - F0) * exp2((-5.55473 * VoH - 6.98316) * VoH);
#endif
}

float clamp_roughness(float r) {
    return clamp(r, MIN_PERCEPTUAL_ROUGHNESS, 1.0);
}

vec3 pbr_direct(vec3 P, vec3 N, vec3 albedo, float roughness_in, float metallic) {
    float roughness = clamp_roughness(roughness_in);
    float alpha = roughness * roughness;
    vec3 V = safe_normalize(-P, N);
    float NoV = max(dot(N, V), MIN_NOV);
    vec3 F0 = mix(vec3(0.04), albedo, metallic);
    vec3 diffuse = albedo * (1.0 - metallic) * (1.0 / PI);
    vec3 sum = vec3(0.0);
    for (int i = 0; i < u_counts.x; ++i) {
        vec3 L;
        vec3 E = light_incident(i, P, L);
        float NoL = clamp(dot(N, L), 0.0, 1.0);
        if (NoL <= 0.0) continue;
        vec3 H = safe_normalize(V + L, N);
        float NoH = clamp(dot(N, H), 0.0, 1.0);
        float VoH = clamp(dot(V, H), 0.0, 1.0);
        vec3 spec = D_GGX(N, H, NoH, alpha) * V_SchlickGGX(NoL, NoV, roughness) * F_Schlick(F0, VoH);
        sum += (diffuse + spec) * E * (NoL * LIGHT_VISIBILITY(L) * LIGHT_SHADOW(i));
    }
    return sum;
}

// A uniform ambient of radiance 1 on a PBR surface: Unreal's analytic environment BRDF (EnvBRDFApprox,
// Karis 2014) for the split sum's (A, B), divided as lib/ambient_energy.glsl says; 'specular' is its
// mirror-like part (what SSR replaces), the return value the whole. AB.y dips below zero for rough
// surfaces (-0.0024 at roughness 1): clamped, or a black metal went negative.
vec3 pbr_ambient(vec3 P, vec3 N, vec3 albedo, float roughness_in, float metallic, out vec3 specular) {
    float roughness = clamp_roughness(roughness_in);
    vec3 V = safe_normalize(-P, N);
    float NoV = max(dot(N, V), MIN_NOV);
    vec3 F0 = mix(vec3(0.04), albedo, metallic);
    const vec4 c0 = vec4(-1.0, -0.0275, -0.572, 0.022);
    const vec4 c1 = vec4(1.0, 0.0425, 1.04, -0.04);
    vec4 r = roughness * c0 + c1;
    float a004 = min(r.x * r.x, exp2(-9.28 * NoV)) * r.x + r.y;
    vec2 AB = vec2(-1.04, 1.04) * a004 + r.zw;
    vec3 rest_w;
    ambient_weights(F0, albedo, metallic, AB, specular, rest_w);
    return specular + rest_w;
}

#endif
