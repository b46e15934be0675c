#version 430 core
// A float image and an unsigned one stored by one pass: each must land in its own texture (moderngl
// sets no unit for a uimage2D; rgraph sets every opaque uniform's unit itself).
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
layout(rgba16f) uniform writeonly image2D u_float;
layout(r32ui) uniform writeonly uimage2D u_uint;
void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    imageStore(u_float, p, vec4(0.25, 0.5, 0.75, 1.0));
    imageStore(u_uint, p, uvec4(7u + uint(p.x)));
}
