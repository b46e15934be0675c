#version 430 core
#include "lib/scene_transform.glsl"

out vec3 v_view_pos;
out vec3 v_view_normal;
out vec2 v_uv;
flat out uint v_object;

void main() {
    uint object;
    vec4 view = scene_view_position(object);
    gl_Position = u_proj * view;
    v_view_pos = view.xyz;
    v_view_normal = mat3(u_view) * (objects[object].normal_matrix * in_normal);
    v_uv = in_uv;
    v_object = object;
}
