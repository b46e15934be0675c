#version 430 core
#include "lib/ssr.glsl"
layout(location = 0) out vec4 o_reflection;
void main() { o_reflection = ssr_at(ivec2(gl_FragCoord.xy)); }
