#version 430 core
// A deterministic pattern in level 0 of u_out: what the mip tests average down.
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
layout(rgba16f) uniform writeonly image2D u_out;
void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, imageSize(u_out)))) return;
    vec2 f = vec2(p);
    imageStore(u_out, p, vec4(fract(f.x * 0.37 + f.y * 0.11), fract(f.y * 0.23), float((p.x ^ p.y) & 3) / 3.0, 1.0));
}
