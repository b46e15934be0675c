#version 430 core
// The scene's triangles into the visibility buffer, in compute. Two kinds of pass (VIS_TILES):
//   0: one invocation a triangle (a grid-stride loop over SceneDraws' triangle count): back-face,
//      frustum and small-triangle culling (no pixel centre inside its bounds); a triangle whose bounds
//      cover more than VIS_SMALL_AREA pixels is binned, one entry per VIS_TILE^2 tile, for
//   1: one work group a bin entry: its invocations share the tile's pixels.
// VIS_PHASE 0 writes the depth (two-pass scheme) or the whole 64-bit key; VIS_PHASE 1 (two-pass only)
// writes the id where its depth is the pixel's. Ties go to the lower triangle id either way.
#if VIS_ATOMICS == 1 || (VIS_ATOMICS == 0 && RGRAPH_ATOMIC_INT64)
#define VIS_INT64 1
#extension GL_ARB_gpu_shader_int64 : require
#extension GL_NV_shader_atomic_int64 : require
#else
#define VIS_INT64 0
#endif
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
#include "lib/visibility.glsl"
#include "lib/vis_buffer.glsl"

// The inverted key (lib/vis_buffer.glsl: zero is empty), so atomicMax keeps the nearest. A plain read
// first: a fragment already behind the stored one skips the atomic (atomicMax only ever raises the
// value, so the result is the same).
void vis_write(uint i, uint depth_bits, uint t) {
#if VIS_INT64
    uint64_t key = ~((uint64_t(depth_bits) << 32) | uint64_t(t));
    if (vis_keys[i] < key) atomicMax(vis_keys[i], key);
#elif VIS_PHASE == 0
    if (vis_words[2u * i + 1u] < ~depth_bits) atomicMax(vis_words[2u * i + 1u], ~depth_bits);
#else
    if (vis_words[2u * i + 1u] == ~depth_bits) atomicMax(vis_words[2u * i], ~t);
#endif
}

void vis_pixel(VisTriangle T, uint t, ivec2 px) {
    vec3 bary;
    float z;
    if (!vis_sample(T, vec2(px) + 0.5, VIS_EDGE_EPS, bary, z)) return;
    float d = z * 0.5 + 0.5;
    if (!(d >= 0.0 && d <= 1.0)) return;  // near and far planes
    vis_write(uint(px.y) * uint(u_viewport.x) + uint(px.x), floatBitsToUint(d), t);
}

// The pixels whose centres may be covered: the bounds of the triangle clipped to the near plane.
bool vis_bounds(VisTriangle T, out ivec4 box) {
    vec2 lo = vec2(1e30), hi = vec2(-1e30);
    for (int i = 0; i < 3; ++i) {
        vec4 a = T.clip[i], b = T.clip[(i + 1) % 3];
        float da = a.z + a.w, db = b.z + b.w;  // >= 0 in front of the near plane
        if (da >= 0.0 && a.w > 0.0) { lo = min(lo, a.xy / a.w); hi = max(hi, a.xy / a.w); }
        if ((da >= 0.0) != (db >= 0.0)) {
            vec4 p = mix(a, b, da / (da - db));
            if (p.w > 0.0) { lo = min(lo, p.xy / p.w); hi = max(hi, p.xy / p.w); }
        }
    }
    vec2 size = u_viewport.xy;
    const float snap = VIS_EDGE_RULE != 0 ? 1.0 / 256.0 : 0.0;  // snapped vertices may move that far
    vec2 pl = clamp((lo * 0.5 + 0.5) * size - 0.5 - snap, vec2(-1.0), size);
    vec2 ph = clamp((hi * 0.5 + 0.5) * size - 0.5 + snap, vec2(-1.0), size);
    box = ivec4(ivec2(ceil(max(pl, vec2(0.0)))), ivec2(floor(min(ph, size - 1.0))));
    return all(lessThanEqual(box.xy, box.zw));
}

bool vis_outside(VisTriangle T) {
    vec4 a = T.clip[0], b = T.clip[1], c = T.clip[2];
    return (a.x < -a.w && b.x < -b.w && c.x < -c.w) || (a.x > a.w && b.x > b.w && c.x > c.w)
        || (a.y < -a.w && b.y < -b.w && c.y < -c.w) || (a.y > a.w && b.y > b.w && c.y > c.w)
        || (a.z < -a.w && b.z < -b.w && c.z < -c.w) || (a.z > a.w && b.z > b.w && c.z > c.w);
}

#if VIS_TILES == 0
// Bins a large triangle; false when its entries do not fit (then the invocation rasterises it itself).
bool vis_bin(uint t, ivec4 box) {
    ivec4 tiles = box / VIS_TILE;
    uint nx = uint(tiles.z - tiles.x + 1), count = nx * uint(tiles.w - tiles.y + 1);
    uint base = atomicAdd(vis_bin_count, count);
    uint cap = uint(VIS_BIN_CAPACITY);
    bool fits = base + count <= cap && base + count >= base;
    for (uint k = 0u; k < count && base + k < cap; ++k) {
        uvec2 tile = uvec2(tiles.xy) + uvec2(k % nx, k / nx);
        vis_bins[base + k] = fits ? uvec2(t, tile.x | (tile.y << 16)) : uvec2(VIS_EMPTY);
    }
    return fits;
}

void vis_triangle_pass(uint t) {
    VisTriangle T = vis_triangle(t);
#if VIS_CULL_BACK
    if (!(T.orient > 0.0)) return;
#else
    if (T.orient == 0.0) return;
#endif
    ivec4 box;
    if (vis_outside(T) || !vis_bounds(T, box)) return;  // frustum; no pixel centre in its bounds
    ivec2 extent = box.zw - box.xy + 1;
    if (extent.x * extent.y > VIS_SMALL_AREA) {
#if VIS_PHASE == 0 || VIS_INT64
        if (vis_bin(t, box)) return;
#else
        if (vis_bin_count <= uint(VIS_BIN_CAPACITY)) return;  // nothing overflowed: the tile pass has it
#endif
    }
    for (int y = box.y; y <= box.w; ++y)
        for (int x = box.x; x <= box.z; ++x)
            vis_pixel(T, t, ivec2(x, y));
}

void main() {
#if VIS_PHASE == 1 && VIS_INT64
    return;  // one pass writes the whole 64-bit key
#endif
    uint n = scene_counts.x, stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    for (uint t = gl_GlobalInvocationID.x; t < n; t += stride) vis_triangle_pass(t);
}
#else
void main() {
#if VIS_PHASE == 1 && VIS_INT64
    return;
#endif
    uint n = min(vis_bin_count, uint(VIS_BIN_CAPACITY));
    for (uint e = gl_WorkGroupID.x; e < n; e += gl_NumWorkGroups.x) {
        uvec2 entry = vis_bins[e];
        if (entry.x == VIS_EMPTY) continue;
        VisTriangle T = vis_triangle(entry.x);
        ivec4 box;
        vis_bounds(T, box);
        ivec2 tile = ivec2(entry.y & 0xFFFFu, entry.y >> 16) * VIS_TILE;
        ivec4 b = ivec4(max(box.xy, tile), min(box.zw, tile + VIS_TILE - 1));
        for (int i = int(gl_LocalInvocationIndex); i < VIS_TILE * VIS_TILE; i += int(gl_WorkGroupSize.x)) {
            ivec2 px = tile + ivec2(i % VIS_TILE, i / VIS_TILE);
            if (all(greaterThanEqual(px, b.xy)) && all(lessThanEqual(px, b.zw))) vis_pixel(T, entry.x, px);
        }
    }
}
#endif
