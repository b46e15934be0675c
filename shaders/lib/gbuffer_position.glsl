// Reading the G-buffer's position, whatever holds it. By default (gbuffer.position_format=depth) the
// pipeline binds the depth buffer itself: no position target is written or cleared (clears and
// exported bytes are what a G-buffer pass costs on a GPU with few ROPs), and the view-space position
// is rebuilt from the depth and the pixel through u_inv_proj. With a one-channel colour target (r32f)
// the linear view depth is stored; with rgba16f/rgba32f, (P.xyz, depth). Linear depth 0 means
// background: the depth buffer's clear value 1.0 (the far plane) maps to it, so no target needs a
// clear to mark the background. U_POSITION_COMPONENTS / U_POSITION_IS_DEPTH come from the bound format.
#ifndef RGRAPH_GBUFFER_POSITION_GLSL
#define RGRAPH_GBUFFER_POSITION_GLSL

// The pixel's centre in normalised device coordinates.
vec2 pixel_ndc(ivec2 px, ivec2 size) {
    return (vec2(px) + 0.5) / vec2(size) * 2.0 - 1.0;
}

#ifdef AO_SCALE
// The full-resolution pixel an AO texel stands for (its centre), for any AO_SCALE: where SSAO computed
// the texel and where its accumulation reprojects it from.
ivec2 ao_source_pixel_of(ivec2 ao_px, ivec2 full) {
    return clamp(ivec2((vec2(ao_px) + 0.5) / AO_SCALE), ivec2(0), full - 1);
}
#endif

// A depth texture's texel, sampled at its centre: the texel itself under nearest filtering (the
// bindings' default) or linear, on any device. llvmpipe samples a depth texture several times faster
// than it texelFetches one (SSAO's 64 lookups a pixel: the frame 54.5 -> 44.4 ms at 640x360).
float depth_texel(sampler2D depth, ivec2 px) {
    return textureLod(depth, (vec2(px) + 0.5) / vec2(textureSize(depth, 0)), 0.0).r;
}

// The linear depth of a depth-buffer value (0 on background, the clear value 1.0).
float linear_depth(float d) {
    if (!(d < 1.0)) return 0.0;
    // -z from the depth alone: rows 2 and 3 of the inverse projection, whose x and y terms are 0 for
    // perspective (symmetric or not) and orthographic projections
    float zn = d * 2.0 - 1.0;
    float z = u_inv_proj[2][2] * zn + u_inv_proj[3][2];
    float w = u_inv_proj[2][3] * zn + u_inv_proj[3][3];
    return max(-z / w, 0.0);
}

float load_depth(sampler2D positions, ivec2 px) {
#if defined(U_POSITION_IS_DEPTH)
    return linear_depth(depth_texel(positions, px));
#elif U_POSITION_COMPONENTS == 1
    return texelFetch(positions, px, 0).r;
#else
    return texelFetch(positions, px, 0).w;
#endif
}

// (P.xyz, linear depth); P = 0 on background
vec4 load_position(sampler2D positions, ivec2 px) {
#if defined(U_POSITION_IS_DEPTH)
    float d = depth_texel(positions, px);
    if (!(d < 1.0)) return vec4(0.0);
    vec4 p = u_inv_proj * vec4(pixel_ndc(px, textureSize(positions, 0)), d * 2.0 - 1.0, 1.0);
    vec3 P = p.xyz / p.w;
    return vec4(P, max(-P.z, 0.0));
#elif U_POSITION_COMPONENTS == 1
    float d = texelFetch(positions, px, 0).r;
    // the pixel's ray through its point on the NEAR plane: on the far plane w = 1/far cancels to 0 in
    // float32 once far/near reaches ~1e8 (P became Inf * 0 = NaN)
    vec4 near_point = u_inv_proj * vec4(pixel_ndc(px, textureSize(positions, 0)), -1.0, 1.0);
    vec3 dir = near_point.xyz / near_point.w;
    return d > 0.0 ? vec4(dir * (d / -dir.z), d) : vec4(0.0);
#else
    return texelFetch(positions, px, 0);
#endif
}
#endif
