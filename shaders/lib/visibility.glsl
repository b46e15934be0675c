// Shared by the visibility-buffer passes (pipelines/visibility.yaml): a triangle in clip space and
// its homogeneous barycentrics (Olano & Greer 1997, "Triangle scan conversion using 2D homogeneous
// coordinates"), which need no clipping against the near plane and give, at a pixel's NDC p,
//   u = inverse(M) * (p, 1),  M = (c0.xyw, c1.xyw, c2.xyw):
// the point is inside and in front of the camera iff every u_i >= 0, the perspective-correct
// barycentrics are u / sum(u) and the NDC depth is dot(u, (c0.z, c1.z, c2.z)). That form loses
// precision to cancellation (depth off by ~1e-3 relative), so a triangle wholly in front of the near
// plane uses 2D edge functions in pixel units instead, as the hardware does (z/w interpolated in
// screen space); only triangles crossing the near plane take the homogeneous form.
// The visibility buffer holds, per pixel, uvec2(triangle id, depth bits), each word inverted (zero is
// empty): the layout of one uint64 ~(depth << 32 | id) where 64-bit atomics exist, or two 32-bit words
// written in two passes (lib/vis_buffer.glsl).
#include "lib/frame.glsl"
#include "lib/scene_geometry.glsl"

const uint VIS_EMPTY = 0xFFFFFFFFu;
#ifndef VIS_EDGE_RULE
#define VIS_EDGE_RULE 0  // see vis_covers_snapped
#endif

struct VisTriangle {
    vec4 clip[3];       // clip-space vertices
    vec3 view[3];       // view-space positions
    mat3 inv;           // inverse of M (rows: the three edge functions in homogeneous form)
    vec2 screen[3];     // pixel coordinates (front triangles)
    vec3 zw;            // NDC depth of each vertex (front triangles)
    vec3 inv_w;
    float orient;       // > 0 for a counter-clockwise (front-facing) triangle: 2D area or det(M)
    bool front;         // every vertex in front of the camera (w > near / 2): the 2D form
#if VIS_EDGE_RULE != 0
    dvec2 snap[3];      // front triangles: the vertices snapped to 1/256 pixel, in 1/256 units, taken
    double snap_area;   // counter-clockwise (a clockwise one's edges reversed: its twice-area is > 0)
#endif
    uint object;
    uvec3 verts;
};

// The same arithmetic as lib/scene_transform.glsl (world, then view, then clip), so depths agree
// with the raster path's to a few ulps.
VisTriangle vis_triangle(uint t) {
    VisTriangle T;
    T.verts = scene_triangle(t, T.object);
    mat4 model = objects[T.object].model;
    for (int i = 0; i < 3; ++i) {
        vec4 view = u_view * (model * vec4(scene_vertex_position(T.verts[i]), 1.0));
        T.view[i] = view.xyz;
        T.clip[i] = u_proj * view;
    }
    float wmin = min(T.clip[0].w, min(T.clip[1].w, T.clip[2].w));
    T.front = u_clip.z == 0.0 || wmin > 0.5 * u_clip.x;
    if (T.front) {
        for (int i = 0; i < 3; ++i) {
            T.inv_w[i] = 1.0 / T.clip[i].w;
            T.screen[i] = (T.clip[i].xy * T.inv_w[i] * 0.5 + 0.5) * u_viewport.xy;
            T.zw[i] = T.clip[i].z * T.inv_w[i];
        }
        vec2 a = T.screen[1] - T.screen[0], b = T.screen[2] - T.screen[0];
        T.orient = a.x * b.y - a.y * b.x;
        T.inv = mat3(0.0);
#if VIS_EDGE_RULE != 0
        for (int i = 0; i < 3; ++i) T.snap[i] = round(dvec2(T.screen[i]) * 256.0lf);
        T.snap_area = (T.snap[1].x - T.snap[0].x) * (T.snap[2].y - T.snap[0].y)
                    - (T.snap[1].y - T.snap[0].y) * (T.snap[2].x - T.snap[0].x);
        if (T.snap_area < 0.0lf) {
            dvec2 t = T.snap[1];
            T.snap[1] = T.snap[2];
            T.snap[2] = t;
            T.snap_area = -T.snap_area;
        }
#endif
    } else {
        mat3 M = mat3(T.clip[0].xyw, T.clip[1].xyw, T.clip[2].xyw);
        T.orient = determinant(M);
        T.inv = T.orient != 0.0 ? inverse(M) : mat3(0.0);
    }
    return T;
}

float vis_edge(vec2 a, vec2 b, vec2 p) {
    return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

// Which pixel centres a triangle wholly in front of the near plane covers, by the rule VIS_EDGE_RULE names:
//   0 inclusive: every centre on or inside its edges, widened by VIS_EDGE_EPS of its area (float edge
//     functions; shared edges overlap, never crack: a centre on one is drawn twice, the nearer id kept);
//   1 top-left, 2 bottom-left: as hardware rasterisers do, the vertices snapped to 1/256 pixel and the edge
//     functions exact (doubles: 2^22 x 2^22 products fit in 53 bits), a centre on an edge owned by the
//     triangle whose edge it is on the top (1) or bottom (2) side, or the left, in GL's y-up window
//     coordinates. llvmpipe in a framebuffer object follows 2 (D3D's top-left rule in the framebuffer's
//     memory order, row 0 first); with it the visibility G-buffer is the raster one at every pixel of the
//     test scenes (tests/test_visibility.py); benchmarks/vis_edges.py measures each rule on a device.
#if VIS_EDGE_RULE != 0
bool vis_owns_edge(dvec2 d) {  // d: the edge's direction, the triangle taken counter-clockwise
#if VIS_EDGE_RULE == 1
    return d.y < 0.0lf || (d.y == 0.0lf && d.x < 0.0lf);
#else
    return d.y < 0.0lf || (d.y == 0.0lf && d.x > 0.0lf);
#endif
}

bool vis_covers_snapped(VisTriangle T, ivec2 px) {
    if (T.snap_area == 0.0lf) return false;
    dvec2 p = dvec2(px) * 256.0lf + 128.0lf;
    for (int i = 0; i < 3; ++i) {
        dvec2 a = T.snap[(i + 1) % 3], b = T.snap[(i + 2) % 3];
        double e = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
        if (e < 0.0lf || (e == 0.0lf && !vis_owns_edge(b - a))) return false;
    }
    return true;
}
#endif

// At pixel centre p (window pixels): whether the triangle covers it (edges inclusive, widened by
// VIS_EDGE_EPS of the triangle's area so shared edges overlap and never crack), the perspective-correct
// barycentrics and the NDC depth.
bool vis_sample(VisTriangle T, vec2 p, float eps, out vec3 bary, out float z_ndc) {
    if (T.front) {
        vec3 e = vec3(vis_edge(T.screen[1], T.screen[2], p), vis_edge(T.screen[2], T.screen[0], p),
                      vis_edge(T.screen[0], T.screen[1], p));
        vec3 l = e / T.orient;
        z_ndc = dot(l, T.zw);
        vec3 q = l * T.inv_w;
        bary = q / (q.x + q.y + q.z);
#if VIS_EDGE_RULE != 0
        if (eps > 0.0) return vis_covers_snapped(T, ivec2(floor(p)));  // the rasteriser's test (eps 0: a resolve's)
#endif
        return all(greaterThanEqual(l, vec3(-eps)));
    }
    vec3 u = T.inv * vec3(p * 2.0 * u_viewport.zw - 1.0, 1.0);
    float s = u.x + u.y + u.z;
    bary = u / s;
    z_ndc = dot(u, vec3(T.clip[0].z, T.clip[1].z, T.clip[2].z));
    return s > 0.0 && all(greaterThanEqual(u, vec3(-eps * s)));
}

