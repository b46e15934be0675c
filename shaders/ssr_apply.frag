#version 430 core
// Adds the reflections to the lit image (additive blending into it: it does not sample it), in place
// of the ambient specular they replace (lib/ssr_apply.glsl).
#include "lib/ssr_apply.glsl"
layout(location = 0) out vec4 o_color;
void main() {
    o_color = vec4(ssr_change(ivec2(gl_FragCoord.xy)), 0.0);
}
