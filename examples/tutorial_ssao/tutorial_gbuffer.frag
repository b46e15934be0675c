#version 430 core
in vec3 frag_pos;
in vec3 normal;
uniform vec3 u_albedo;
layout(location = 0) out vec4 g_position;
layout(location = 1) out vec4 g_normal;
layout(location = 2) out vec4 g_albedo;

void main() {
    g_position = vec4(frag_pos, 1.0);
    vec3 n = normal;
    float len = length(n);
    g_normal = vec4(len > 0.0 ? n / len : vec3(0.0, 0.0, 1.0), 1.0);
    g_albedo = vec4(u_albedo, 1.0);
}
