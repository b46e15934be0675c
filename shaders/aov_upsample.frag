#version 430 core
// AOV helper: a (possibly lower-resolution) single-channel texture at the output size, upsampled the
// way the composition does (depth-aware), so the AOV shows exactly what the lighting used.
// When the producer is culled (no occluders, effect disabled) the AOV is 1: nothing was occluded.
#include "lib/frame.glsl"
uniform sampler2D u_position;
#include "lib/gbuffer_position.glsl"
#ifdef HAS_U_SRC
uniform sampler2D u_src;
#include "lib/upsample.glsl"
#endif
layout(location = 0) out float o_value;
void main() {
    o_value = 1.0;
#ifdef HAS_U_SRC
    ivec2 px = ivec2(gl_FragCoord.xy);
    float depth = load_depth(u_position, px);
    if (depth > 0.0) o_value = ao_upsample(u_src, u_position, px, depth);
#endif
}
