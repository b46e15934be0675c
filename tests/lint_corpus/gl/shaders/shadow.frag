#version 430 core
uniform sampler2DShadow u_shadow;
in vec2 v_uv;
out vec4 o_color;
void main() { o_color = vec4(texture(u_shadow, vec3(v_uv, 0.5))); }
