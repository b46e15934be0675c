#version 430 core
// Once per plan: the environment's radiance projected onto 9 real spherical harmonics and convolved with
// the clamped cosine (Ramamoorthi & Hanrahan 2001: A0 = pi, A1 = 2 pi / 3, A2 = pi / 4), so the
// composition's irradiance is one dot product. One work group; each invocation sums a stripe of texels
// (weighted by their solid angle), then a tree reduction in shared memory.
layout(local_size_x = 128) in;
#include "lib/ibl.glsl"
uniform sampler2D u_environment;
layout(std430) writeonly buffer IrradianceSH { vec4 sh_out[9]; };
shared vec3 partial[128][9];

void main() {
    uint t = gl_LocalInvocationID.x;
    ivec2 size = textureSize(u_environment, 0);
    vec3 acc[9];
    for (int k = 0; k < 9; ++k) acc[k] = vec3(0.0);
    float dphi = 2.0 * IBL_PI / float(size.x), dtheta = IBL_PI / float(size.y);
    for (int i = int(t); i < size.x * size.y; i += 128) {
        ivec2 p = ivec2(i % size.x, i / size.x);
        vec2 uv = (vec2(p) + 0.5) / vec2(size);
        vec3 d = env_dir(uv);
        float w = dphi * dtheta * sin((1.0 - uv.y) * IBL_PI);
        vec3 L = texelFetch(u_environment, p, 0).rgb * w;
        float b[9] = float[9](0.282095, 0.488603 * d.y, 0.488603 * d.z, 0.488603 * d.x, 1.092548 * d.x * d.y,
                              1.092548 * d.y * d.z, 0.315392 * (3.0 * d.z * d.z - 1.0), 1.092548 * d.x * d.z,
                              0.546274 * (d.x * d.x - d.y * d.y));
        for (int k = 0; k < 9; ++k) acc[k] += L * b[k];
    }
    for (int k = 0; k < 9; ++k) partial[t][k] = acc[k];
    barrier();
    for (uint s = 64u; s > 0u; s >>= 1) {
        if (t < s)
            for (int k = 0; k < 9; ++k) partial[t][k] += partial[t + s][k];
        barrier();
    }
    if (t == 0u) {
        const float A[9] = float[9](IBL_PI, 2.0 * IBL_PI / 3.0, 2.0 * IBL_PI / 3.0, 2.0 * IBL_PI / 3.0,
                                    IBL_PI / 4.0, IBL_PI / 4.0, IBL_PI / 4.0, IBL_PI / 4.0, IBL_PI / 4.0);
        for (int k = 0; k < 9; ++k) sh_out[k] = vec4(partial[0][k] * A[k], 0.0);
    }
}
