#ifndef RGRAPH_AOV_UPSAMPLE_GLSL
#define RGRAPH_AOV_UPSAMPLE_GLSL
// The AO AOVs (aov_upsample.frag / .comp): a (possibly lower-resolution) single-channel texture at the
// output size, upsampled the way the composition does (depth-aware), so the AOV shows exactly what the
// lighting used. When the producer is culled (no occluders, effect disabled) the AOV is 1: nothing was
// occluded.
#include "lib/frame.glsl"
uniform sampler2D u_position;
#include "lib/gbuffer_position.glsl"
#ifdef HAS_U_SRC
uniform sampler2D u_src;
#include "lib/upsample.glsl"
#endif

float aov_upsampled(ivec2 px) {
#ifdef HAS_U_SRC
    float depth = load_depth(u_position, px);
    if (depth > 0.0) return ao_upsample(u_src, u_position, px, depth);
#endif
    return 1.0;
}
#endif
