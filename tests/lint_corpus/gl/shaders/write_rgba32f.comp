#version 430 core
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
layout(rgba32f) uniform writeonly image2D u_out;
void main() { imageStore(u_out, ivec2(gl_GlobalInvocationID.xy), vec4(1.0)); }
