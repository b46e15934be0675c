#ifndef RGRAPH_AMBIENT_ENERGY_GLSL
#define RGRAPH_AMBIENT_ENERGY_GLSL
// How an environment's light divides between the specular lobe and the rest, from the split sum's
// (A, B) at this n.v and roughness (the BRDF LUT, or Karis' fit for a uniform ambient).
//
// PBR_MULTISCATTER 1 (the default, pbr.multiscatter): Fdez-Aguera 2019, "A Multiple-Scattering Microfacet
// Model for Real-Time Image-based Lighting". The single-scattering specular is F0 A + B; the energy a
// single bounce loses (Ems = 1 - (A + B)) comes back as a diffuse-like multiple-scattering lobe with the
// average Fresnel Favg = F0 + (1 - F0) / 21; the diffuse gets what neither specular term took,
// albedo (1 - metallic)(1 - FssEss - Fms Ems). A white furnace then returns exactly 1 for a white
// dielectric and a white metal at every roughness. PBR_MULTISCATTER 0: Unreal's split sum as the
// practice gives it (diffuse albedo (1 - metallic), no compensation: a white dielectric under a white
// sky reflected 1.04..1.27, a rough white metal lost up to 40 %).
#ifndef PBR_MULTISCATTER
#define PBR_MULTISCATTER 1
#endif

// spec_w multiplies the specular (prefiltered, mirror-like) radiance; rest_w the cosine-weighted average
// radiance (irradiance / pi): the diffuse term, and the multiply-scattered light, which is as diffuse
void ambient_weights(vec3 F0, vec3 albedo, float metallic, vec2 AB, out vec3 spec_w, out vec3 rest_w) {
    spec_w = max(F0 * AB.x + AB.y, vec3(0.0));  // Karis' fit's B dips below 0 when rough
#if PBR_MULTISCATTER
    float Ess = clamp(AB.x + AB.y, 0.0, 1.0);
    float Ems = 1.0 - Ess;
    vec3 Favg = F0 + (1.0 - F0) * (1.0 / 21.0);
    vec3 Fms = spec_w * Favg / max(1.0 - Ems * Favg, vec3(1e-4));
    vec3 ms = Fms * Ems;
    rest_w = ms + albedo * (1.0 - metallic) * max(1.0 - spec_w - ms, vec3(0.0));
#else
    rest_w = albedo * (1.0 - metallic);
#endif
}
#endif
