#version 430 core
// The temporal AO accumulation as a fullscreen pass (lib/ao_accumulate.glsl): the AO and the packed
// history as two colour targets.
#include "lib/ao_accumulate.glsl"
layout(location = 0) out float o_ao;
layout(location = 1) out uvec2 o_history;

void main() {
    uvec2 history;
    o_ao = ao_accumulate_at(ivec2(gl_FragCoord.xy), textureSize(u_ao_raw, 0), history);
    o_history = history;
}
