#version 430 core
// DSSAO's senders: the outgoing direct diffuse radiance of every pixel, albedo (1 - metallic) / pi
// times the unshadowed irradiance of all lights. Background is 0.
#include "lib/frame.glsl"
#include "lib/lighting.glsl"
uniform sampler2D u_position;
#include "lib/gbuffer_position.glsl"
uniform sampler2D u_normal;
uniform sampler2D u_albedo;
layout(location = 0) out vec4 o_direct;
void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    vec4 pos = load_position(u_position, px);
    o_direct = vec4(0.0);
    if (!(pos.w > 0.0)) return;
    vec3 n = texelFetch(u_normal, px, 0).xyz;
    n *= inversesqrt(max(dot(n, n), 1e-12));
    vec4 am = texelFetch(u_albedo, px, 0);
    o_direct = vec4(min(lambert_direct(pos.xyz, n, am.rgb * (1.0 - am.a)), vec3(HDR_MAX)), 1.0);
}
