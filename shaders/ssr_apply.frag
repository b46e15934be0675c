#version 430 core
// Adds the reflections to the lit image (additive blending into it: it does not sample it).
uniform sampler2D u_reflection;
layout(location = 0) out vec4 o_color;
void main() {
    vec4 r = texelFetch(u_reflection, ivec2(gl_FragCoord.xy), 0);
    o_color = vec4(min(max(r.rgb, vec3(0.0)), vec3(HDR_MAX)), 0.0);
}
