#version 430 core
// Deferred composition as a compute pass: the same compose() as the fragment pass.
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
#include "lib/composition.glsl"
layout(HDR_IMAGE_FORMAT) uniform writeonly image2D u_out;
#ifdef HAS_U_AMBIENT_SPECULAR
// bound only where SSR runs: the ambient specular its hits replace
layout(HDR_IMAGE_FORMAT) uniform writeonly image2D u_ambient_specular;
#endif
void main() {
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(px, imageSize(u_out)))) return;
    imageStore(u_out, px, compose(px));
#ifdef HAS_U_AMBIENT_SPECULAR
    imageStore(u_ambient_specular, px, vec4(g_ambient_specular, 0.0));
#endif
}
