#ifndef RGRAPH_IBL_SHADING_GLSL
#define RGRAPH_IBL_SHADING_GLSL
// The compositions' image-based terms (view-space inputs): diffuse from the SH irradiance, specular from
// the prefiltered environment times the BRDF LUT's F0 * A + B (or Karis' analytic fit with
// IBL_ANALYTIC_BRDF), and the environment itself where there is no geometry.
#include "lib/ibl.glsl"
#include "lib/ambient_energy.glsl"
#ifndef RGRAPH_ENVIRONMENT_DECLARED
uniform sampler2D u_environment;   // (lib/ibl.glsl declares it where the mirror level reads it)
#endif
#if !IBL_ANALYTIC_BRDF
uniform sampler2D u_brdf_lut;
#endif
#ifndef IBL_IRRADIANCE_CUBE
#define IBL_IRRADIANCE_CUBE 0
#endif
#if IBL_IRRADIANCE_CUBE
uniform samplerCube u_irradiance;  // E(N) convolved into a small cube (examples/ibl_cubemap)

vec3 irradiance(vec3 N_view) {
    return textureLod(u_irradiance, world_dir(N_view), 0.0).rgb;
}
#else
layout(std430) readonly buffer IrradianceSH { vec4 u_irradiance_sh[9]; };

vec3 irradiance(vec3 N_view) {
    vec4 c[9] = u_irradiance_sh;
    return sh9_eval(c, world_dir(N_view));
}
#endif

vec2 env_brdf(float NoV, float roughness) {
#if IBL_ANALYTIC_BRDF
    const vec4 c0 = vec4(-1.0, -0.0275, -0.572, 0.022);
    const vec4 c1 = vec4(1.0, 0.0425, 1.04, -0.04);
    vec4 r = roughness * c0 + c1;
    float a004 = min(r.x * r.x, exp2(-9.28 * NoV)) * r.x + r.y;
    return max(vec2(-1.04, 1.04) * a004 + r.zw, vec2(0.0));
#else
    vec2 size = vec2(textureSize(u_brdf_lut, 0));
    vec2 uv = clamp(vec2(NoV, roughness), 0.5 / size, 1.0 - 0.5 / size);
    return texture(u_brdf_lut, uv).rg;
#endif
}

// The environment's light at a surface: the split sum's specular (the environment prefiltered along R
// times F0 A + B), returned in 'specular' (what SSR replaces), plus the diffuse and multiple-scattering
// share of the irradiance (lib/ambient_energy.glsl).
vec3 ibl_ambient(vec3 P, vec3 N, vec3 albedo, float roughness_in, float metallic, out vec3 specular) {
    float roughness = clamp(roughness_in, 0.0, 1.0);
    vec3 V = normalize(-P);
    float NoV = clamp(dot(N, V), 1e-4, 1.0);
    vec3 F0 = mix(vec3(0.04), albedo, metallic);
    vec3 spec_w, rest_w;
    ambient_weights(F0, albedo, metallic, env_brdf(NoV, roughness), spec_w, rest_w);
    specular = prefiltered(world_dir(reflect(-V, N)), roughness) * spec_w;
    return specular + rest_w * (1.0 / IBL_PI) * irradiance(N);
}

vec3 environment_background(ivec2 px) {
    vec2 ndc = (vec2(px) + 0.5) / u_viewport.xy * 2.0 - 1.0;
    vec4 q = u_inv_proj * vec4(ndc, 1.0, 1.0);
    return textureLod(u_environment, env_uv(world_dir(q.xyz / q.w)), 0.0).rgb;
}
#endif
