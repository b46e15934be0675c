#version 430 core
// Depth-only pre-pass: a vertex stage and no fragment stage at all.
#include "lib/scene_transform.glsl"

void main() {
    uint object;
    gl_Position = u_proj * scene_view_position(object);
}
