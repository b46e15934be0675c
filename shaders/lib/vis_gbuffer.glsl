#ifndef RGRAPH_VIS_GBUFFER_GLSL
#define RGRAPH_VIS_GBUFFER_GLSL
// Visibility buffer -> one pixel's G-buffer texel, shared by the fragment resolve (vis_resolve.frag,
// which writes the raster path's targets and depth) and the compute one (vis_resolve.comp, which stores
// the same values as images and the linear depth instead of a hardware depth: on datacenter GPUs a
// fullscreen fragment pass writing these targets and gl_FragDepth costs ~30x the same bytes from compute).
// Per pixel: the triangle's vertices again, its perspective-correct barycentrics at the pixel centre from
// the triangle itself (homogeneous, lib/visibility.glsl; no screen-space derivatives), then the
// interpolated view position, vertex normal and uv, and the object's material from the Objects table.
// A textured scene's material textures are applied where the pass binds them (HAS_U_MATERIAL_TEXTURES:
// lib/vis_material.glsl, one texture array for every material).
#include "lib/visibility.glsl"

// Stored inverted, zero where empty (lib/vis_buffer.glsl). VIS_EMPTY_AFTER (the compute resolve): the
// pass leaves each pixel it reads empty for the next frame, and the tile bins' count zero.
#if defined(VIS_EMPTY_AFTER) && VIS_EMPTY_AFTER
layout(std430) buffer VisBuffer { uint vis_words[]; };
#include "lib/vis_bins.glsl"
#else
layout(std430) readonly buffer VisBuffer { uint vis_words[]; };
#endif

struct GBufferTexel {
    vec4 normal;         // view-space unit normal, w = roughness
    vec4 albedo;         // albedo, a = metallic
    uint material;       // MATERIAL_LAMBERT or MATERIAL_PBR
    float reflectivity;  // SSR weight
    vec4 emissive;       // emissive rgb, a = material occlusion (1: none)
    vec3 view_pos;       // the surface point, view space
    float depth;         // the depth buffer's value there (window depth, 0..1)
};

#ifdef HAS_U_MATERIAL_TEXTURES
#include "lib/vis_material.glsl"
#endif

// As lib/gbuffer_out.glsl's facing_normal, with the triangle's own orientation and geometric normal.
vec3 vis_facing_normal(vec3 n, VisTriangle T, vec3 view_pos) {
    float len2 = dot(n, n);
    if (!(len2 > 1e-12)) {
        n = normalize(cross(T.view[1] - T.view[0], T.view[2] - T.view[0]));
        if (dot(n, view_pos) > 0.0) n = -n;
    } else {
        n *= inversesqrt(len2);
        if (T.orient < 0.0) n = -n;
    }
    if (any(isnan(n))) n = vec3(0.0, 0.0, 1.0);
    return n;
}

// The G-buffer texel of pixel px (false where no triangle covers it: the background).
bool vis_gbuffer_texel(uvec2 px, out GBufferTexel g) {
    uint i = px.y * uint(u_viewport.x) + px.x;
    uint t = ~vis_words[2u * i];
    uint depth_bits = ~vis_words[2u * i + 1u];
#if defined(VIS_EMPTY_AFTER) && VIS_EMPTY_AFTER
    if (px == uvec2(0)) vis_bin_count = 0u;
    vis_words[2u * i] = 0u;
    vis_words[2u * i + 1u] = 0u;
#endif
    if (t == VIS_EMPTY) return false;
    g.depth = uintBitsToFloat(depth_bits);
    VisTriangle T = vis_triangle(t);
    vec3 b;
    float z;
    vis_sample(T, vec2(px) + 0.5, 0.0, b, z);
    g.view_pos = b.x * T.view[0] + b.y * T.view[1] + b.z * T.view[2];
    ObjectData o = objects[T.object];
    vec3 n_obj = b.x * scene_vertex_normal(T.verts.x) + b.y * scene_vertex_normal(T.verts.y)
               + b.z * scene_vertex_normal(T.verts.z);
    vec3 n = vis_facing_normal(mat3(u_view) * (o.normal_matrix * n_obj), T, g.view_pos);
    if (uint(o.albedo_id.w + 0.5) == uint(MATERIAL_PBR)) {
        g.normal = vec4(n, clamp(o.params.x, 0.0, 1.0));
        g.albedo = vec4(clamp(o.albedo_id.rgb, 0.0, 1.0), clamp(o.params.y, 0.0, 1.0));
        g.emissive = vec4(max(o.emissive.rgb, vec3(0.0)), 1.0);
        g.reflectivity = clamp(o.params.z, 0.0, 1.0);
        g.material = uint(MATERIAL_PBR);
    } else {
        g.normal = vec4(n, 1.0);
        g.albedo = vec4(clamp(o.albedo_id.rgb, 0.0, 1.0), 0.0);
        g.emissive = vec4(0.0, 0.0, 0.0, 1.0);
        g.reflectivity = 0.0;
        g.material = uint(MATERIAL_LAMBERT);
    }
#ifdef HAS_U_MATERIAL_TEXTURES
    vis_apply_textures(g, T.object, vis_surface(T, vec2(px) + 0.5, b, g.view_pos));
#endif
    return true;
}
#endif
