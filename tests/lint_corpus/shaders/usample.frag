#version 430 core
uniform usampler2D u_src;
in vec2 v_uv;
out vec4 o_color;
void main() { o_color = vec4(texelFetch(u_src, ivec2(gl_FragCoord.xy), 0)); }
