// Reading the G-buffer's position target whatever its format. With a one-channel target (r32f, the
// default) only the linear view depth is stored and the view-space position is rebuilt from it and the
// pixel's ray through u_inv_proj (4 bytes a pixel instead of 16: the G-buffer pass is bound by the bytes
// it exports); with rgba16f/rgba32f the position is stored as (P.xyz, depth). Depth 0 means background.
// U_POSITION_COMPONENTS is defined by rgraph from the bound texture's format.
#ifndef RGRAPH_GBUFFER_POSITION_GLSL
#define RGRAPH_GBUFFER_POSITION_GLSL

float load_depth(sampler2D positions, ivec2 px) {
#if U_POSITION_COMPONENTS == 1
    return texelFetch(positions, px, 0).r;
#else
    return texelFetch(positions, px, 0).w;
#endif
}

// (P.xyz, linear depth); P = 0 on background
vec4 load_position(sampler2D positions, ivec2 px) {
#if U_POSITION_COMPONENTS == 1
    float d = texelFetch(positions, px, 0).r;
    vec2 ndc = (vec2(px) + 0.5) / vec2(textureSize(positions, 0)) * 2.0 - 1.0;
    vec4 far_point = u_inv_proj * vec4(ndc, 1.0, 1.0);
    vec3 dir = far_point.xyz / far_point.w;
    return d > 0.0 ? vec4(dir * (d / -dir.z), d) : vec4(0.0);
#else
    return texelFetch(positions, px, 0);
#endif
}
#endif
