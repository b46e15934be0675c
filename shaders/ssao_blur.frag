#version 430 core
// Box blur of the raw AO (reads only that target).
uniform sampler2D u_ao_raw;
#include "lib/box_blur.glsl"
layout(location = 0) out float o_ao;
void main() {
    o_ao = ssao_blur_at(u_ao_raw, ivec2(gl_FragCoord.xy));
}
