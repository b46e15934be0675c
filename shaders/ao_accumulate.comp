#version 430 core
// The temporal AO accumulation as a compute pass (lib/ao_accumulate.glsl), one invocation an AO texel.
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
#include "lib/ao_accumulate.glsl"
layout(r16f) uniform writeonly image2D u_out;            // what the composition reads
layout(rg32ui) uniform writeonly uimage2D u_history_out;  // this frame's packed history

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(u_out);
    if (any(greaterThanEqual(p, size))) return;
    uvec2 history;
    float ao = ao_accumulate_at(p, size, history);
    imageStore(u_out, p, vec4(ao));
    imageStore(u_history_out, p, uvec4(history, 0u, 0u));
}
