#version 430 core
#include "lib/dssao.glsl"
layout(location = 0) out vec4 o_visibility;
layout(location = 1) out vec4 o_bounce;
void main() {
    vec4 vis;
    vec3 bounce;
    dssao_at(ivec2(gl_FragCoord.xy), vis, bounce);
    o_visibility = vis;
    o_bounce = vec4(bounce, 1.0);
}
