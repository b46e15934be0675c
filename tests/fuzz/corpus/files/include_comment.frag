#version 430 core
// shaders/composition.frag with a comment after its #include: valid GLSL preprocessing.
#include "lib/composition.glsl" // the lighting and the G-buffer reads
layout(location = 0) out vec4 o_color;
void main() {
    o_color = compose(ivec2(gl_FragCoord.xy));
}
