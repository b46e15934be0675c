#version 430 core
// README example: a half-resolution "glow" from depth, jittered by the noise texture and a kernel.
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
#include "lib/frame.glsl"
uniform sampler2D u_position;   // the depth buffer
uniform sampler2D u_noise;
#include "lib/gbuffer_position.glsl"
layout(std140) uniform Kernel { vec4 samples[64]; };
layout(rgba16f) uniform writeonly image2D u_out;

void main() {
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(u_out);
    if (any(greaterThanEqual(px, size))) return;
    ivec2 full = textureSize(u_position, 0);
    vec2 uv = (vec2(px) + 0.5) / vec2(size);
    vec3 rnd = texelFetch(u_noise, px % 4, 0).xyz;
    float sum = 0.0;
    for (int i = 0; i < RADIUS * 4 + 1; ++i) {
        vec2 o = (samples[i].xy + rnd.xy * 0.1) * float(RADIUS) / vec2(size);
        ivec2 q = clamp(ivec2((uv + o) * vec2(full)), ivec2(0), full - 1);
        float z = load_depth(u_position, q);
        sum += z > 0.0 ? exp(-0.3 * z) : 0.0;
    }
    imageStore(u_out, px, vec4(vec3(sum / float(RADIUS * 4 + 1)), 1.0));
}
