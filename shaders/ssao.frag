#version 430 core
// SSAO as a fullscreen fragment pass into a single-channel float target.
#include "lib/ssao.glsl"
layout(location = 0) out float o_ao;
void main() {
    o_ao = ssao_at(ao_source_pixel(ivec2(gl_FragCoord.xy)));
}
