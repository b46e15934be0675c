#version 430 core
// AOV helper: AO at the output size, upsampled as the composition does (lib/aov_upsample.glsl);
// aov_upsample.comp is the same in compute.
#include "lib/aov_upsample.glsl"
layout(location = 0) out float o_value;
void main() {
    o_value = aov_upsampled(ivec2(gl_FragCoord.xy));
}
