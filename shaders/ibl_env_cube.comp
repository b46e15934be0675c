#version 430 core
// Once per plan: the scene's equirectangular environment resampled into a cube map (one invocation per
// texel of each face: dispatch z is the face), the cube's mip chain then built from it (generate_mips):
// what the prefilter's filtered importance sampling reads.
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
#include "lib/ibl.glsl"
#include "lib/cube.glsl"
uniform sampler2D u_environment;
layout(rgba32f) uniform writeonly imageCube u_cube;

void main() {
    ivec3 p = ivec3(gl_GlobalInvocationID);
    int size = imageSize(u_cube).x;
    if (p.x >= size || p.y >= size || p.z > 5) return;
    vec3 d = cube_dir(p.z, (vec2(p.xy) + 0.5) / float(size));
    // a face texel covers (2/size)^2 of a unit cube face; the equirect texel at the equator 2pi/width: read
    // the environment's level whose texel is about as large (no aliasing of a finer environment)
    float lod = max(log2(float(textureSize(u_environment, 0).x) / (4.0 * float(size))), 0.0);
    imageStore(u_cube, p, vec4(textureLod(u_environment, env_uv(d), lod).rgb, 1.0));
}
