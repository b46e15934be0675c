#version 430 core
// Tutorial-style transform: plain model/view/projection uniforms (model set before each object's draw).
layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

out vec3 frag_pos;   // view space
out vec3 normal;     // view space

void main() {
    vec4 view_pos = view * model * vec4(in_position, 1.0);
    frag_pos = view_pos.xyz;
    normal = transpose(inverse(mat3(view * model))) * in_normal;
    gl_Position = projection * view_pos;
}
