// The one vertex transform shared by the depth pre-pass and the G-buffer passes.
// `invariant gl_Position` plus identical arithmetic makes their depths bit-identical,
// so a G-buffer pass can test LESS_OR_EQUAL against the pre-pass depth.
#include "lib/frame.glsl"
#include "lib/objects.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_uv;
layout(location = 3) in uint in_object;

invariant gl_Position;

vec4 scene_view_position(out uint object) {
    object = in_object;
    vec4 world = objects[in_object].model * vec4(in_position, 1.0);
    return u_view * world;
}
