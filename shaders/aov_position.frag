#version 430 core
// AOV helper: the view-space position and linear depth, whatever the G-buffer's position format,
// rebuilt exactly as every screen pass rebuilds it.
#include "lib/frame.glsl"
uniform sampler2D u_position;
#include "lib/gbuffer_position.glsl"
layout(location = 0) out vec4 o_position;
void main() {
    o_position = load_position(u_position, ivec2(gl_FragCoord.xy));
}
