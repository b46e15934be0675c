#version 430 core
// Radiance above the threshold, averaged over the 2x2 full-resolution texels under this half-resolution one.
uniform sampler2D u_hdr;
uniform float u_threshold;
layout(location = 0) out vec4 o_bright;

void main() {
    ivec2 base = ivec2(gl_FragCoord.xy) * 2;
    ivec2 last = textureSize(u_hdr, 0) - 1;
    vec3 sum = vec3(0.0);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2; ++x)
            sum += max(texelFetch(u_hdr, min(base + ivec2(x, y), last), 0).rgb - vec3(u_threshold), vec3(0.0));
    o_bright = vec4(sum * 0.25, 1.0);
}
