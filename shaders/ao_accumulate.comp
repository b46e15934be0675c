#version 430 core
// Temporal accumulation of the raw AO (a history: last frame's result read as ao_temporal@prev): with a
// still camera each pixel's AO of this frame, taken with the next of the noise tile's rotations, is
// blended into the running mean (weight 1 / (frame + 1), down to u_alpha): the noise falls as the
// frames add rotations, the detail a spatial blur would cost is kept.
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
#include "lib/frame.glsl"
uniform sampler2D u_ao_raw;
uniform sampler2D u_history;
uniform float u_alpha;
layout(r32f) uniform writeonly image2D u_out;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, imageSize(u_out)))) return;
    float alpha = max(u_alpha, 1.0 / float(u_counts.y + 1));
    imageStore(u_out, p, vec4(mix(texelFetch(u_history, p, 0).r, texelFetch(u_ao_raw, p, 0).r, alpha)));
}
