#version 430 core
// Deferred composition as a fullscreen fragment pass.
#include "lib/composition.glsl"
layout(location = 0) out vec4 o_color;
void main() {
    o_color = compose(ivec2(gl_FragCoord.xy));
}
