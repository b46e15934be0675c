#version 430 core
uniform sampler2D u_a;
uniform sampler2D u_b;
in vec2 v_uv;
out vec4 o_color;
void main() { o_color = texture(u_a, v_uv) + texture(u_b, v_uv); }
