#version 430 core
// An image (u_a) plus a sampled texture (u_b) into u_out: a pass waiting on two kinds of access.
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
layout(rgba16f) uniform readonly image2D u_a;
uniform sampler2D u_b;
layout(rgba16f) uniform writeonly image2D u_out;
void main() { ivec2 p = ivec2(gl_GlobalInvocationID.xy); imageStore(u_out, p, imageLoad(u_a, p) + texelFetch(u_b, p, 0)); }
