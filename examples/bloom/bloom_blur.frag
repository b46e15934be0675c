#version 430 core
// One direction of a separable 9-tap Gaussian: weights[0] at the centre, weights[k] at +-k texels,
// edges clamped (the texel at the border repeats).
uniform sampler2D u_src;
uniform ivec2 u_direction;   // (1, 0) horizontal, (0, 1) vertical
uniform float u_weights[5];
layout(location = 0) out vec4 o_color;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    ivec2 last = textureSize(u_src, 0) - 1;
    vec3 sum = texelFetch(u_src, p, 0).rgb * u_weights[0];
    for (int k = 1; k < 5; ++k) {
        sum += texelFetch(u_src, clamp(p + k * u_direction, ivec2(0), last), 0).rgb * u_weights[k];
        sum += texelFetch(u_src, clamp(p - k * u_direction, ivec2(0), last), 0).rgb * u_weights[k];
    }
    o_color = vec4(sum, 1.0);
}
