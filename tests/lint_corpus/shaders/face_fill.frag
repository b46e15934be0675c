#version 430 core
// A cube face or array layer filled with its own index (what the view tests read back).
uniform float u_value;
out vec4 o_color;
void main() { o_color = vec4(u_value, 0.0, 0.0, 1.0); }
