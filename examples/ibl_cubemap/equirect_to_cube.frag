#version 430 core
// Step 1 of the chapter: the equirectangular HDR map onto the six faces of a cube, one face a pass copy.
#include "lib/ibl.glsl"
#include "face.glsl"
uniform sampler2D u_equirect;
out vec4 o_color;
void main() {
    o_color = vec4(textureLod(u_equirect, env_uv(face_direction()), 0.0).rgb, 1.0);
}
