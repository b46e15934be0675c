#version 430 core
// Visibility buffer: every pixel empty (zero: lib/vis_buffer.glsl stores keys inverted), no tile bins.
// Only the fragment resolve needs it: the compute resolve leaves the buffer empty for the next frame.
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
#include "lib/frame.glsl"
#include "lib/vis_buffer.glsl"

void main() {
    uvec2 px = gl_GlobalInvocationID.xy;
    uvec2 size = uvec2(u_viewport.xy);
    if (px == uvec2(0)) vis_bin_count = 0u;
    if (any(greaterThanEqual(px, size))) return;
    uint i = px.y * size.x + px.x;
    vis_words[2u * i] = 0u;
    vis_words[2u * i + 1u] = 0u;
}
