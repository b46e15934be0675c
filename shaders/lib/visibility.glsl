// Shared by the visibility-buffer passes (pipelines/visibility.yaml): a triangle in clip space and
// its homogeneous barycentrics (Olano & Greer 1997, "Triangle scan conversion using 2D homogeneous
// coordinates"), which need no clipping against the near plane and give, at a pixel's NDC p,
//   u = inverse(M) * (p, 1),  M = (c0.xyw, c1.xyw, c2.xyw):
// the point is inside and in front of the camera iff every u_i >= 0, the perspective-correct
// barycentrics are u / sum(u) and the NDC depth is dot(u, (c0.z, c1.z, c2.z)). That form loses
// precision to cancellation (depth off by ~1e-3 relative), so a triangle wholly in front of the near
// plane uses 2D edge functions in pixel units instead, as the hardware does (z/w interpolated in
// screen space); only triangles crossing the near plane take the homogeneous form.
// The visibility buffer holds, per pixel, uvec2(triangle id, depth bits): the layout of one uint64
// (depth << 32 | id) where 64-bit atomics exist, or two 32-bit words written in two passes.
#include "lib/frame.glsl"
#include "lib/scene_geometry.glsl"

const uint VIS_EMPTY = 0xFFFFFFFFu;

struct VisTriangle {
    vec4 clip[3];       // clip-space vertices
    vec3 view[3];       // view-space positions
    mat3 inv;           // inverse of M (rows: the three edge functions in homogeneous form)
    vec2 screen[3];     // pixel coordinates (front triangles)
    vec3 zw;            // NDC depth of each vertex (front triangles)
    vec3 inv_w;
    float orient;       // > 0 for a counter-clockwise (front-facing) triangle: 2D area or det(M)
    bool front;         // every vertex in front of the camera (w > near / 2): the 2D form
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
        return all(greaterThanEqual(l, vec3(-eps)));
    }
    vec3 u = T.inv * vec3(p * 2.0 * u_viewport.zw - 1.0, 1.0);
    float s = u.x + u.y + u.z;
    bary = u / s;
    z_ndc = dot(u, vec3(T.clip[0].z, T.clip[1].z, T.clip[2].z));
    return s > 0.0 && all(greaterThanEqual(u, vec3(-eps * s)));
}

