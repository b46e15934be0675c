#version 430 core
// Deferred composition as a fullscreen fragment pass.
#include "lib/composition.glsl"
layout(location = 0) out vec4 o_color;
layout(location = 1) out vec4 o_ambient_specular;   // attached only where SSR reads it (else GL_NONE)
void main() {
    o_color = compose(ivec2(gl_FragCoord.xy));
    o_ambient_specular = vec4(g_ambient_specular, 0.0);
}
