#version 430 core
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
layout(rgba16f) uniform readonly image2D u_in;
layout(rgba16f) uniform writeonly image2D u_out;
void main() { ivec2 p = ivec2(gl_GlobalInvocationID.xy); imageStore(u_out, p, imageLoad(u_in, p)); }
