#version 430 core
// Copies u_in (the seed corpus' one-sampler fullscreen pass).
uniform sampler2D u_in;
out vec4 o_color;
void main() { o_color = texelFetch(u_in, ivec2(gl_FragCoord.xy), 0); }
