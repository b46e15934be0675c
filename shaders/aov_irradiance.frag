#version 430 core
// AOV helper: the irradiance E(N) at each pixel (lib/aov_irradiance.glsl); aov_irradiance.comp is the same in compute.
#include "lib/aov_irradiance.glsl"
layout(location = 0) out vec4 o_irradiance;
void main() {
    o_irradiance = aov_irradiance(ivec2(gl_FragCoord.xy));
}
