#version 430 core
// Each layer of a 2D array, one per column of the output.
uniform sampler2DArray u_layers;
in vec2 v_uv;
out vec4 o_color;
void main() { o_color = texture(u_layers, vec3(v_uv, floor(v_uv.x * float(LAYERS)))); }
