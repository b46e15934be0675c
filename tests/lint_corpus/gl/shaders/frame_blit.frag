#version 430 core
#include "lib/frame.glsl"
uniform sampler2D u_src;
uniform float u_gain;
uniform vec3 u_taps[4];

in vec2 v_uv;
out vec4 o_color;
void main() { o_color = texture(u_src, v_uv) * u_gain + vec4(u_taps[1], 0.0) + u_view[0] * 0.0; }
