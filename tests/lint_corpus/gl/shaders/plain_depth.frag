#version 430 core
uniform sampler2D u_depth;
in vec2 v_uv;
out vec4 o_color;
void main() { o_color = texture(u_depth, v_uv); }
