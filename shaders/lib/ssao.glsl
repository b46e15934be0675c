// Screen-space ambient occlusion (Crytek / normal-oriented hemisphere, as in the practice), shared by
// the fragment pass (ssao.frag), the compute pass (ssao.comp) and DSSAO (lib/dssao.glsl), so all of
// them compute the same function. Everything is in VIEW space: P and N from the G-buffer, the kernel
// rotated into a TBN frame built from N and a tiled random vector, sample points projected with u_proj
// and compared with the G-buffer depth at their pixel. Defines: SSAO_SAMPLES, SSAO_RADIUS, SSAO_BIAS,
// AO_SCALE.
#ifndef RGRAPH_SSAO_GLSL
#define RGRAPH_SSAO_GLSL
#include "lib/frame.glsl"
#include "lib/gbuffer_position.glsl"

uniform sampler2D u_position;   // view-space P, w = linear depth (0 = background)
uniform sampler2D u_normal;     // view-space N
#ifndef SSAO_TEMPORAL
#define SSAO_TEMPORAL 0
#endif
#ifndef SSAO_SLICES
#define SSAO_SLICES 1   // the kernel taken a strided slice a frame (SSAO_SAMPLES / SSAO_SLICES samples): slice 0,
                        // or with SSAO_TEMPORAL the frame's
#endif
uniform sampler2D u_noise;      // NxN random rotation vectors (xy), tiled over the screen
layout(std140) uniform Kernel { vec4 u_kernel[SSAO_SAMPLES]; };   // hemisphere, z >= 0
#ifndef SSAO_DEINTERLEAVED
#define SSAO_DEINTERLEAVED 0
#endif
#if SSAO_DEINTERLEAVED
// Deinterleaved sampling (Bavoil 2014): the linear depth split into SSAO_NOISE^2 quarter-size layers, one
// per offset of the noise tile; every pixel of a layer has the same kernel rotation, so neighbouring
// invocations fetch neighbouring texels of one small layer (cache-coherent) instead of scattering.
uniform sampler2DArray u_depth_layers;
int g_ssao_layer = 0;
#endif

// The full-resolution pixel an AO texel stands for (its centre), for any AO_SCALE.
ivec2 ao_source_pixel(ivec2 ao_px) {
    return ao_source_pixel_of(ao_px, textureSize(u_position, 0));
}

vec3 safe_unit(vec3 v, vec3 fallback) {
    float l2 = dot(v, v);
    return l2 > 1e-12 ? v * inversesqrt(l2) : fallback;
}

// The receiver's frame. A kernel point's clip position is linear in the kernel vector, so it is
// u_proj * P plus clip_tbn * k: four FMAs a component per sample instead of a 3x3 and a 4x4 product.
struct SsaoFrame {
    vec3 P;
    vec3 N;
    mat3 TBN;         // takes the kernel (z up) to view space around N
    vec4 clip_p;      // u_proj * P
    mat3x4 clip_tbn;  // u_proj * (TBN * SSAO_RADIUS)
    vec2 size;        // of the position texture
    vec2 inv_size;
    int slice;        // the kernel's first sample this frame (SSAO_TEMPORAL with SSAO_SLICES > 1; else 0)
    vec4 plane;       // the receiver's plane against texel rays: dot(N, ray(texel)) = plane.x tx + plane.y ty + plane.z; plane.w = dot(N, P)
};

// false on background
bool ssao_frame(ivec2 px, out SsaoFrame f) {
    vec4 pos = load_position(u_position, px);
    f.P = pos.xyz;
    f.N = vec3(0.0, 0.0, 1.0);
    f.TBN = mat3(1.0);
    f.clip_p = vec4(0.0, 0.0, 0.0, 1.0);
    f.clip_tbn = mat3x4(0.0);
    f.plane = vec4(0.0);
    f.size = vec2(textureSize(u_position, 0));
    f.inv_size = 1.0 / f.size;
    f.slice = 0;
    if (!(pos.w > 0.0)) return false;
    vec3 N = safe_unit(texelFetch(u_normal, px, 0).xyz, vec3(0.0, 0.0, 1.0));
    ivec2 nsize = textureSize(u_noise, 0);
#if SSAO_TEMPORAL
    // each frame a pixel takes the next of the tile's R rotations: over R frames every pixel sees them
    // all, which a temporal accumulation averages (the blur's job, without its loss of detail); with
    // SSAO_SLICES S the kernel's strided slice (k + k / R) mod S too, so R * S frames hold every
    // rotation with every sample once (when R + 1 and S have no common factor: R = 16, S a power of 2)
    int k = u_counts.y;
    int rotations = nsize.x * nsize.y;
    int r = k % rotations;
    ivec2 shift = ivec2(r % nsize.x, r / nsize.x);
    f.slice = (k + k / rotations) % SSAO_SLICES;
    vec3 rvec = texelFetch(u_noise, (px + shift) % nsize, 0).xyz;
#else
    vec3 rvec = texelFetch(u_noise, px % nsize, 0).xyz;
#endif
    vec3 T = rvec - N * dot(rvec, N);                     // Gram-Schmidt
    if (dot(T, T) < 1e-8) T = abs(N.x) < 0.9 ? cross(N, vec3(1.0, 0.0, 0.0)) : cross(N, vec3(0.0, 1.0, 0.0));
    T = normalize(T);
    f.N = N;
    f.TBN = mat3(T, cross(N, T), N);
    f.clip_p = u_proj * vec4(f.P, 1.0);
    f.clip_tbn = mat3x4(u_proj * vec4(f.TBN[0] * SSAO_RADIUS, 0.0), u_proj * vec4(f.TBN[1] * SSAO_RADIUS, 0.0),
                        u_proj * vec4(f.TBN[2] * SSAO_RADIUS, 0.0));
    // the view ray through texel t's centre is linear in t: ((ndc + shear) / focal, -1), ndc = (t + 0.5) 2/size - 1
    vec2 focal = vec2(u_proj[0][0], u_proj[1][1]);
    vec2 step_ = 2.0 * f.inv_size / focal;
    vec2 origin = (f.inv_size - 1.0 + vec2(u_proj[2][0], u_proj[2][1])) / focal;
    f.plane = vec4(N.xy * step_, dot(N, vec3(origin, -1.0)), dot(N, f.P));
    return true;
}

// Sample i: its point S, and how much it is occluded (0..1, range-checked). 'hit' is the G-buffer
// pixel it projects to (valid when the return value is > 0). Branch-free: every lane fetches (at a
// clamped pixel) and the validity multiplies, which a SIMD software rasteriser (llvmpipe) runs faster
// than the per-lane early returns; the value is the same.
float ssao_sample(int i, SsaoFrame f, out vec3 S, out ivec2 hit) {
    vec3 k = u_kernel[i].xyz;
    S = f.P + f.TBN * (k * SSAO_RADIUS);
    vec4 clip = f.clip_p + f.clip_tbn * k;
    bool front = clip.w > 1e-6;                            // behind the camera: unoccluded
    vec2 uv = clip.xy / (front ? clip.w : 1.0) * 0.5 + 0.5;
    bool on_screen = front && all(greaterThanEqual(uv, vec2(0.0))) && all(lessThan(uv, vec2(1.0)));
    hit = clamp(ivec2(uv * f.size), ivec2(0), ivec2(f.size) - 1);
#if SSAO_DEINTERLEAVED
    // the sample's depth from this pixel's layer: the texel of the layer's sub-grid (every N-th pixel, at
    // this pixel's offset) nearest the sample, and 'hit' the pixel that texel stands for
    ivec2 offset = ivec2(g_ssao_layer % SSAO_NOISE, g_ssao_layer / SSAO_NOISE);
    ivec2 t = clamp((hit - offset + SSAO_NOISE / 2) / SSAO_NOISE, ivec2(0), textureSize(u_depth_layers, 0).xy - 1);
    hit = t * SSAO_NOISE + offset;
    float depth = texelFetch(u_depth_layers, ivec3(t, g_ssao_layer), 0).r;
#elif defined(U_POSITION_IS_DEPTH)
    float depth = linear_depth(textureLod(u_position, uv, 0.0).r);  // nearest, clamped: the texel 'hit' names
#else
    float depth = load_depth(u_position, hit);
#endif
    float scene_z = -depth;
    float range = smoothstep(0.0, 1.0, SSAO_RADIUS / max(abs(f.P.z - scene_z), 1e-6));
    // The receiver's own plane never occludes: S is on the camera's side of it. Where the texel S falls
    // in lies on that plane (its depth is the plane's along the texel's ray), the surface under S is the
    // plane, whatever depth the texel's centre has: a floor far away or at a grazing angle spans many
    // units within one texel, and its centre's depth made S look buried (open floors darkened with
    // distance: MAE 0.067 against ray tracing on a long floor, 0.0007 now).
    // (the plane's depth along the ray is dot(N, P) / facing; compared multiplied through, no division)
    float facing = dot(f.plane.xy, vec2(hit)) + f.plane.z;
    bool own_plane = facing < 0.0 && abs(depth * facing - f.plane.w) <= (SSAO_BIAS + 1e-3 * depth) * -facing;
    // off screen, or background (never occludes): 0
    bool occludes = on_screen && depth > 0.0 && !own_plane && scene_z >= S.z + SSAO_BIAS;
    return occludes ? range : 0.0;
}

float ssao_at(ivec2 px) {
    SsaoFrame f;
    if (!ssao_frame(px, f)) return 1.0;                    // background: nothing to occlude
    float occlusion = 0.0;
#if SSAO_SLICES > 1
    // this frame's strided slice: samples slice, slice + S, ... (each slice spans the kernel's radii)
    int taken = 0;
    for (int i = f.slice; i < SSAO_SAMPLES; i += SSAO_SLICES, ++taken) {
#else
    const int taken = SSAO_SAMPLES;
    for (int i = 0; i < SSAO_SAMPLES; ++i) {
#endif
        vec3 S;
        ivec2 hit;
        occlusion += ssao_sample(i, f, S, hit);
    }
    return clamp(1.0 - occlusion / float(taken), 0.0, 1.0);
}

#endif
