#version 430 core
// Exponential distance fog over the lit image, one invocation per pixel:
//   d = |P|, the eye-to-surface distance in view space (P rebuilt from the depth buffer)
//   f = exp(-density * d), how much of the surface still shows (1 = no fog)
//   out.rgb = lit.rgb * f + fog_color * (1 - f); background (no surface) gets f = 0: the fog colour.
// The lit image is read and written in place (each invocation touches only its own pixel); alpha,
// which marks geometry, is kept. f also goes to a single-channel image, for the `fog` AOV.
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;

// The Frame block (u_inv_proj, which load_position needs), the position input, and its reader
// load_position(): (P.xyz, linear depth), all 0 on background. Keep each #include alone on its line.
#include "lib/frame.glsl"
uniform sampler2D u_position;
#include "lib/gbuffer_position.glsl"

uniform float u_density;    // fog.density: a uniform, so changing it recompiles nothing
uniform vec3 u_fog_color;   // fog.color

layout(HDR_IMAGE_FORMAT) uniform image2D u_lit;   // read and written: neither readonly nor writeonly
layout(FOG_IMAGE_FORMAT) uniform writeonly image2D u_fog;

void main() {
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(px, imageSize(u_lit)))) return;   // the last groups overhang the image

    vec4 P = load_position(u_position, px);
    float f = P.w > 0.0 ? exp(-u_density * length(P.xyz)) : 0.0;

    vec4 lit = imageLoad(u_lit, px);
    imageStore(u_lit, px, vec4(mix(u_fog_color, lit.rgb, f), lit.a));   // mix(a, b, t) = a(1-t) + bt
    imageStore(u_fog, px, vec4(f));
}
