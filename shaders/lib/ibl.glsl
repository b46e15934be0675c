#ifndef RGRAPH_IBL_GLSL
#define RGRAPH_IBL_GLSL
// Image-based lighting (split sum, Karis 2013) for the compositions: the diffuse term from the
// environment's irradiance in 9 spherical-harmonic coefficients, the specular term from the environment
// prefiltered with GGX (alpha = roughness^2) at IBL_LEVELS roughness levels stacked in one texture, times
// F0 * A + B from the BRDF LUT (or Karis' analytic fit). All built once per plan by fragments/ibl.yaml.
// Directions: world space; the equirectangular layout of rgraph/scene/environment.py (u from the azimuth
// about +Y measured from -Z towards +X; the texture's t = 1 at the top, +Y).
#include "lib/frame.glsl"

const float IBL_PI = 3.14159265358979;

vec2 env_uv(vec3 d) {
    float phi = atan(d.x, -d.z);
    float theta = acos(clamp(d.y, -1.0, 1.0));
    return vec2((phi + IBL_PI) / (2.0 * IBL_PI), 1.0 - theta / IBL_PI);
}

vec3 env_dir(vec2 uv) {
    float phi = uv.x * 2.0 * IBL_PI - IBL_PI;
    float theta = (1.0 - uv.y) * IBL_PI;
    float st = sin(theta);
    return vec3(st * sin(phi), cos(theta), -st * cos(phi));
}

vec3 world_dir(vec3 d_view) {
    return normalize(mat3(u_inv_view) * d_view);
}

// Irradiance E(n) from 9 real SH coefficients already convolved with the clamped cosine (A_l folded in).
vec3 sh9_eval(vec4 c[9], vec3 n) {
    return max(c[0].rgb * 0.282095
        + c[1].rgb * (0.488603 * n.y) + c[2].rgb * (0.488603 * n.z) + c[3].rgb * (0.488603 * n.x)
        + c[4].rgb * (1.092548 * n.x * n.y) + c[5].rgb * (1.092548 * n.y * n.z)
        + c[6].rgb * (0.315392 * (3.0 * n.z * n.z - 1.0)) + c[7].rgb * (1.092548 * n.x * n.z)
        + c[8].rgb * (0.546274 * (n.x * n.x - n.y * n.y)), vec3(0.0));
}

#ifdef HAS_U_PREFILTERED
#ifndef IBL_CUBE
#define IBL_CUBE 0
#endif
#if IBL_CUBE
uniform samplerCube u_prefiltered;  // a cube whose mip chain is the roughness ladder (fragments/ibl_cube.yaml)
// Prefiltered radiance along R (world) at `roughness`: trilinear between the two nearest roughness levels.
vec3 prefiltered(vec3 R, float roughness) {
    return textureLod(u_prefiltered, R, clamp(roughness, 0.0, 1.0) * float(IBL_LEVELS - 1)).rgb;
}
#else
uniform sampler2D u_prefiltered;   // IBL_LEVELS equirectangular levels stacked bottom (roughness 0) to top
#ifdef HAS_U_ENVIRONMENT
uniform sampler2D u_environment;   // the environment itself (float32, ibl.environment_size): the mirror level
#define RGRAPH_ENVIRONMENT_DECLARED 1
#endif
// One prefiltered level along uv: bilinear, clamped inside its band of the stack.
vec3 prefiltered_level(vec2 uv, float level) {
    float levels = float(IBL_LEVELS);
    float h = float(textureSize(u_prefiltered, 0).y) / levels;
    float y = clamp(uv.y * h, 0.5, h - 0.5);
    return texture(u_prefiltered, vec2(uv.x, (level * h + y) / (h * levels))).rgb;
}

// Prefiltered radiance along R (world) at `roughness`: linear between the two nearest levels. The mirror
// level (roughness 0) is the environment itself at its own resolution in float32, not the stack's band 0
// (ibl.prefilter_size wide, 1/4 of it by default): a one-texel sun sampled there at 1/4 resolution kept
// 4.4 % of its light, or all of it, as it fell between texels.
vec3 prefiltered(vec3 R, float roughness) {
    float l = clamp(roughness, 0.0, 1.0) * float(IBL_LEVELS - 1);
    float l0 = floor(l);
    float l1 = min(l0 + 1.0, float(IBL_LEVELS - 1));
    vec2 uv = env_uv(R);
#ifdef HAS_U_ENVIRONMENT
    vec3 a = l0 < 0.5 ? textureLod(u_environment, uv, 0.0).rgb : prefiltered_level(uv, l0);
#else
    vec3 a = prefiltered_level(uv, l0);
#endif
    return mix(a, prefiltered_level(uv, l1), l - l0);
}
#endif
#endif
#endif
