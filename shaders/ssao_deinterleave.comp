#version 430 core
// SSAO's deinterleaved depth (ssao.deinterleave): layer l of the array holds the linear depth of every
// SSAO_NOISE-th pixel at offset (l % N, l / N); texel q of it is pixel q * N + offset (0 outside the image,
// which SSAO reads as background: it never occludes).
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
#include "lib/frame.glsl"
uniform sampler2D u_position;
#include "lib/gbuffer_position.glsl"
layout(r32f) uniform writeonly image2DArray u_layers;

void main() {
    ivec3 q = ivec3(gl_GlobalInvocationID.xy, int(gl_WorkGroupID.z));
    if (any(greaterThanEqual(q, imageSize(u_layers)))) return;
    ivec2 px = q.xy * SSAO_NOISE + ivec2(q.z % SSAO_NOISE, q.z / SSAO_NOISE);
    ivec2 size = textureSize(u_position, 0);
    float depth = all(lessThan(px, size)) ? load_depth(u_position, px) : 0.0;
    imageStore(u_layers, q, vec4(depth));
}
