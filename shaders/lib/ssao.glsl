// Screen-space ambient occlusion (Crytek / normal-oriented hemisphere, as in the practice), shared by
// the fragment pass (ssao.frag) and the compute pass (ssao.comp) so both compute the same function.
// Everything is in VIEW space: P and N from the G-buffer, the kernel rotated into a TBN frame built
// from N and a 4x4 tiled random vector, sample points projected with u_proj and compared with the
// G-buffer depth at their pixel. Defines: SSAO_SAMPLES, SSAO_RADIUS, SSAO_BIAS, AO_SCALE.
#ifndef RGRAPH_SSAO_GLSL
#define RGRAPH_SSAO_GLSL
#include "lib/frame.glsl"

uniform sampler2D u_position;   // view-space P, w = linear depth (0 = background)
uniform sampler2D u_normal;     // view-space N
uniform sampler2D u_noise;      // NxN random rotation vectors (xy), tiled over the screen
layout(std140) uniform Kernel { vec4 u_kernel[SSAO_SAMPLES]; };   // hemisphere, z >= 0

// The full-resolution pixel an AO texel stands for (its centre), for any AO_SCALE.
ivec2 ao_source_pixel(ivec2 ao_px) {
    ivec2 full = textureSize(u_position, 0);
    return clamp(ivec2((vec2(ao_px) + 0.5) / AO_SCALE), ivec2(0), full - 1);
}

float ssao_at(ivec2 px) {
    vec4 pos = texelFetch(u_position, px, 0);
    if (!(pos.w > 0.0)) return 1.0;                       // background: nothing to occlude
    vec3 P = pos.xyz;
    vec3 N = texelFetch(u_normal, px, 0).xyz;
    float n2 = dot(N, N);
    N = n2 > 1e-12 ? N * inversesqrt(n2) : vec3(0.0, 0.0, 1.0);
    ivec2 nsize = textureSize(u_noise, 0);
    vec3 rvec = texelFetch(u_noise, px % nsize, 0).xyz;
    vec3 T = rvec - N * dot(rvec, N);                     // Gram-Schmidt
    if (dot(T, T) < 1e-8) T = abs(N.x) < 0.9 ? cross(N, vec3(1.0, 0.0, 0.0)) : cross(N, vec3(0.0, 1.0, 0.0));
    T = normalize(T);
    mat3 TBN = mat3(T, cross(N, T), N);
    vec2 size = vec2(textureSize(u_position, 0));
    float occlusion = 0.0;
    for (int i = 0; i < SSAO_SAMPLES; ++i) {
        vec3 S = P + TBN * (u_kernel[i].xyz * SSAO_RADIUS);
        vec4 clip = u_proj * vec4(S, 1.0);
        if (clip.w <= 1e-6) continue;                      // behind the camera: unoccluded
        vec2 uv = clip.xy / clip.w * 0.5 + 0.5;
        if (any(lessThan(uv, vec2(0.0))) || any(greaterThanEqual(uv, vec2(1.0)))) continue;  // off screen
        vec4 scene = texelFetch(u_position, ivec2(uv * size), 0);
        if (!(scene.w > 0.0)) continue;                    // background never occludes
        float range = smoothstep(0.0, 1.0, SSAO_RADIUS / max(abs(P.z - scene.z), 1e-6));
        occlusion += (scene.z >= S.z + SSAO_BIAS ? 1.0 : 0.0) * range;
    }
    return clamp(1.0 - occlusion / float(SSAO_SAMPLES), 0.0, 1.0);
}

#endif
