#version 430 core
// AOV helper: the irradiance the composition's diffuse IBL term uses at each pixel's normal (E(N) from
// the 9 SH coefficients), 0 on the background.
#include "lib/frame.glsl"
#include "lib/ibl.glsl"
uniform sampler2D u_position;
#include "lib/gbuffer_position.glsl"
uniform sampler2D u_normal;
layout(std430) readonly buffer IrradianceSH { vec4 u_irradiance_sh[9]; };
layout(location = 0) out vec4 o_irradiance;
void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    vec4 pos = load_position(u_position, px);
    if (!(pos.w > 0.0)) { o_irradiance = vec4(0.0); return; }
    vec3 n = texelFetch(u_normal, px, 0).xyz;
    vec4 c[9] = u_irradiance_sh;
    o_irradiance = vec4(sh9_eval(c, world_dir(n * inversesqrt(max(dot(n, n), 1e-12)))), 1.0);
}
