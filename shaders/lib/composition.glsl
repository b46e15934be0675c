#ifndef RGRAPH_COMPOSITION_GLSL
#define RGRAPH_COMPOSITION_GLSL
// Deferred composition, shared by composition.frag and composition.comp: reads the G-buffer,
// branches on the material id, sums the lights. Optional inputs (HAS_U_AO, HAS_U_VISIBILITY, ...)
// exist only when their producer runs.
#include "lib/frame.glsl"
#ifdef HAS_U_VISIBILITY
// DSSAO: each light is weighted by the visibility of its direction (2-band SH per pixel)
#include "lib/sh.glsl"
uniform sampler2D u_visibility;
uniform sampler2D u_bounce;
vec4 g_visibility = vec4(1.0, 0.0, 0.0, 0.0);
#define LIGHT_VISIBILITY(L) sh_visibility(g_visibility, N, L)
#endif
#include "lib/shadow_params.glsl"
#if defined(HAS_U_SHADOW_ATLAS) || defined(HAS_U_SHADOW_CUBES)
// shadow maps: each light's term times its shadow-map visibility
#include "lib/shadows.glsl"
#define LIGHT_SHADOW(i) shadow_visibility(i, P, N)
#endif
#include "lib/lighting.glsl"
#if MATERIAL_PBR_ENABLED
#include "lib/brdf.glsl"
#endif
#ifdef HAS_U_PREFILTERED
// image-based lighting replaces the constant ambient (fragments/ibl.yaml)
#include "lib/ibl_shading.glsl"
#endif

uniform sampler2D u_position;
#include "lib/gbuffer_position.glsl"
uniform sampler2D u_normal;
uniform sampler2D u_albedo;
#ifdef HAS_U_EMISSIVE
uniform sampler2D u_emissive;   // bound only when the scene has emission or textures
#endif
uniform usampler2D u_material;
#ifdef HAS_U_AO
uniform sampler2D u_ao;
#include "lib/upsample.glsl"
#endif
#ifdef HAS_U_REFLECTION
uniform sampler2D u_reflection;
#endif

// The occluded ambient specular compose() added at its pixel (0 for Lambert and the background):
// the composition stores it only where SSR reads it (HAS_U_AMBIENT_SPECULAR / an attached location 1).
vec3 g_ambient_specular = vec3(0.0);

vec4 compose(ivec2 px) {
    // the background is where the depth says so: the material target is not cleared
    vec4 pos = load_position(u_position, px);
#ifdef HAS_U_PREFILTERED
    if (!(pos.w > 0.0)) return vec4(environment_background(px), 0.0);
#else
    if (!(pos.w > 0.0)) return vec4(u_background.rgb, 0.0);
#endif
    uint material = texelFetch(u_material, px, 0).r;
    vec4 nr = texelFetch(u_normal, px, 0);
    vec4 am = texelFetch(u_albedo, px, 0);
#ifdef HAS_U_EMISSIVE
    vec4 em = texelFetch(u_emissive, px, 0);
#else
    vec4 em = vec4(0.0, 0.0, 0.0, 1.0);
#endif
    vec3 P = pos.xyz;
    vec3 N = nr.xyz * inversesqrt(max(dot(nr.xyz, nr.xyz), 1e-12));
    vec3 albedo = am.rgb;

#ifdef HAS_U_VISIBILITY
    g_visibility = texelFetch(u_visibility, px, 0);
#endif
    vec3 direct;
    vec3 ambient;
    vec3 ambient_specular = vec3(0.0);   // the part of the ambient that is a mirror image of the surroundings
#if MATERIAL_PBR_ENABLED
    if (material == uint(MATERIAL_PBR)) {
        direct = pbr_direct(P, N, albedo, nr.w, am.a);
#ifdef HAS_U_PREFILTERED
        ambient = ibl_ambient(P, N, albedo, nr.w, am.a, ambient_specular);
#else
        ambient = pbr_ambient(P, N, albedo, nr.w, am.a, ambient_specular) * u_ambient.rgb;
        ambient_specular *= u_ambient.rgb;
#endif
    } else
#endif
    {
        direct = lambert_direct(P, N, albedo);
#ifdef HAS_U_PREFILTERED
        ambient = albedo * (1.0 / PI) * irradiance(N);
#else
        ambient = albedo * u_ambient.rgb;
#endif
    }
    // the material's own occlusion texture, then SSAO's or DSSAO's: what occludes the ambient
    float ambient_occlusion = em.a;
#ifdef HAS_U_VISIBILITY
    // directional occlusion already weighted each light; the mean visibility occludes the ambient,
    // and occluders send one diffuse bounce
    ambient_occlusion *= g_visibility.x;
    vec3 color = direct + ambient * ambient_occlusion;
    color += albedo * (1.0 - am.a) * (1.0 / PI) * max(texelFetch(u_bounce, px, 0).rgb, vec3(0.0)) * DSSAO_BOUNCE;
#else
    float ao = 1.0;
#ifdef HAS_U_AO
    ao = ao_upsample(u_ao, u_position, px, pos.w);
#endif
    ambient_occlusion *= ao;
#if AO_AMBIENT_ONLY
    vec3 color = direct + ambient * ambient_occlusion;
#else
    // As the practice asks: the occlusion multiplies the result of the lights.
    vec3 color = (direct + ambient * em.a) * ao;
#endif
#endif
    // what SSR's hits replace (ssr_apply): exactly the ambient specular added here, occluded as it was
    g_ambient_specular = min(ambient_specular * ambient_occlusion, vec3(HDR_MAX));
    if (any(isnan(g_ambient_specular))) g_ambient_specular = vec3(0.0);
#ifdef HAS_U_REFLECTION
    color += texelFetch(u_reflection, px, 0).rgb;
#endif
    color += em.rgb;
    color = clamp(color, vec3(0.0), vec3(HDR_MAX));
    if (any(isnan(color))) color = vec3(0.0);
    return vec4(color, 1.0);
}
#endif
