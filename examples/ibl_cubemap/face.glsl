// Which direction a fragment of a cube face looks along: the face's index comes in as u_face, the
// fragment's position on the face from gl_FragCoord (the face's size from u_face_size).
#include "lib/cube.glsl"
uniform int u_face;
uniform float u_face_size;

vec3 face_direction() {
    return cube_dir(u_face, gl_FragCoord.xy / u_face_size);
}
