#version 430 core
// Last frame's value plus one: a history read as <name>@prev, written back as <name>.
uniform sampler2D u_prev;
out vec4 o_color;
void main() { o_color = texelFetch(u_prev, ivec2(gl_FragCoord.xy), 0) + vec4(1.0); }
