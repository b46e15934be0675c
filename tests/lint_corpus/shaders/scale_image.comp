#version 430 core
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
layout(rgba16f) uniform image2D u_img;
layout(rgba16f) uniform image2D u_other;
void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    imageStore(u_img, p, imageLoad(u_img, p) * 0.5);  // read and written: access read_write
    imageStore(u_other, p, vec4(imageLoad(u_other, p).rgb, 1.0));
}
