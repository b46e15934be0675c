#ifndef RGRAPH_NORMAL_MAP_GLSL
#define RGRAPH_NORMAL_MAP_GLSL
// A tangent-space normal-map texel applied to the interpolated normal N without stored tangents: Schüler's
// cotangent frame from the surface's screen-space derivatives (dp/dx, dp/dy of the view position and of
// the uv). The raster G-buffer passes give it dFdx/dFdy; the visibility resolve, which has no quads, the
// same derivatives from the triangle at the neighbouring pixel centres (lib/vis_material.glsl).
// glTF's v runs down the image, so "up" in the normal map is -dp/dv.
vec3 perturb_normal_grad(vec3 N, vec3 dp1, vec3 dp2, vec2 duv1, vec2 duv2, vec3 tangent_normal) {
    vec3 dp2perp = cross(dp2, N);
    vec3 dp1perp = cross(N, dp1);
    vec3 T = dp2perp * duv1.x + dp1perp * duv2.x;
    vec3 B = dp2perp * duv1.y + dp1perp * duv2.y;
    float m = max(dot(T, T), dot(B, B));
    if (!(m > 1e-30)) return N;                        // no usable uv derivatives
    float inv = inversesqrt(m);
    vec3 n = mat3(T * inv, -B * inv, N) * tangent_normal;
    float l2 = dot(n, n);
    if (!(l2 > 1e-12)) return N;                       // a degenerate normal-map texel
    n *= inversesqrt(l2);
    return dot(n, N) > 0.0 ? n : N;                    // never bend the normal past the surface
}
#endif
