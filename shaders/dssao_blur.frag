#version 430 core
// The SSAO box blur, over both DSSAO targets.
uniform sampler2D u_visibility_raw;
uniform sampler2D u_bounce_raw;
#include "lib/box_blur.glsl"
layout(location = 0) out vec4 o_visibility;
layout(location = 1) out vec4 o_bounce;
void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    o_visibility = box_blur4(u_visibility_raw, px);
    o_bounce = box_blur4(u_bounce_raw, px);
}
