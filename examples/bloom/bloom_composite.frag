#version 430 core
// The lit image plus the blurred light, upsampled bilinearly from half resolution.
uniform sampler2D u_hdr;
uniform sampler2D u_bloom;
uniform float u_strength;
layout(location = 0) out vec4 o_color;

void main() {
    vec2 uv = gl_FragCoord.xy / vec2(textureSize(u_hdr, 0));
    vec4 lit = texelFetch(u_hdr, ivec2(gl_FragCoord.xy), 0);
    o_color = vec4(lit.rgb + u_strength * texture(u_bloom, uv).rgb, lit.a);
}
