#version 430 core
// AOV helper: one light's shadow-map visibility (lib/aov_shadow.glsl); aov_shadow.comp is the same in compute.
#include "lib/aov_shadow.glsl"
layout(location = 0) out float o_visibility;
void main() {
    o_visibility = aov_shadow(ivec2(gl_FragCoord.xy));
}
