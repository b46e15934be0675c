#ifndef RGRAPH_AOV_IRRADIANCE_GLSL
#define RGRAPH_AOV_IRRADIANCE_GLSL
// The irradiance AOV (aov_irradiance.frag / .comp): E(N) from the 9 SH coefficients the composition's
// diffuse IBL term uses, at a pixel's normal; 0 on the background.
#include "lib/frame.glsl"
#include "lib/ibl.glsl"
uniform sampler2D u_position;
#include "lib/gbuffer_position.glsl"
uniform sampler2D u_normal;
layout(std430) readonly buffer IrradianceSH { vec4 u_irradiance_sh[9]; };

vec4 aov_irradiance(ivec2 px) {
    vec4 pos = load_position(u_position, px);
    if (!(pos.w > 0.0)) return vec4(0.0);
    vec3 n = texelFetch(u_normal, px, 0).xyz;
    vec4 c[9] = u_irradiance_sh;
    return vec4(sh9_eval(c, world_dir(n * inversesqrt(max(dot(n, n), 1e-12)))), 1.0);
}
#endif
