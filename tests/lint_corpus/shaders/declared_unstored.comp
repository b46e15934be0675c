#version 430 core
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
layout(rgba16f) uniform writeonly image2D u_out;
layout(rgba16f) uniform writeonly image2D u_extra;  // declared, never stored: u_extra in a comment does not count
#define TARGET u_out
void main() { imageStore(TARGET, ivec2(gl_GlobalInvocationID.xy), vec4(1.0)); }
