#ifndef RGRAPH_VIS_MATERIAL_GLSL
#define RGRAPH_VIS_MATERIAL_GLSL
// Material textures for the visibility resolve, which shades every material in one dispatch: the scene's
// images as layers of one array (generator material_textures, linear: sRGB decoded when it was made) and
// per object each slot's layer (generator material_layers, -1: none). With no quads there are no implicit
// derivatives: the uv and view-position derivatives come from the same triangle evaluated at the next
// pixel centres to the right and above (what a fragment quad's dFdx/dFdy differences are), and the
// lookups are textureGrad, so mip selection and anisotropy follow them as the raster pass's do.
#include "lib/normal_map.glsl"

uniform sampler2DArray u_material_textures;
layout(std430) readonly buffer MaterialLayers { ivec4 material_layers[]; };

struct VisSurface {
    vec2 uv, duv_dx, duv_dy;
    vec3 dp_dx, dp_dy;
};

vec3 vis_interpolate3(vec3 b, vec3 a0, vec3 a1, vec3 a2) { return b.x * a0 + b.y * a1 + b.z * a2; }

VisSurface vis_surface(VisTriangle T, vec2 p, vec3 b, vec3 view_pos) {
    vec2 uv0 = scene_vertex_uv(T.verts.x), uv1 = scene_vertex_uv(T.verts.y), uv2 = scene_vertex_uv(T.verts.z);
    vec3 bx, by;
    float z;
    vis_sample(T, p + vec2(1.0, 0.0), 0.0, bx, z);  // outside the triangle too: its plane extended, as a quad's helpers
    vis_sample(T, p + vec2(0.0, 1.0), 0.0, by, z);
    VisSurface s;
    s.uv = b.x * uv0 + b.y * uv1 + b.z * uv2;
    s.duv_dx = (bx.x * uv0 + bx.y * uv1 + bx.z * uv2) - s.uv;
    s.duv_dy = (by.x * uv0 + by.y * uv1 + by.z * uv2) - s.uv;
    s.dp_dx = vis_interpolate3(bx, T.view[0], T.view[1], T.view[2]) - view_pos;
    s.dp_dy = vis_interpolate3(by, T.view[0], T.view[1], T.view[2]) - view_pos;
    if (any(isnan(vec4(s.duv_dx, s.duv_dy))) || any(isinf(vec4(s.duv_dx, s.duv_dy)))) {
        s.duv_dx = vec2(0.0);
        s.duv_dy = vec2(0.0);
    }
    return s;
}

vec4 vis_texel(int layer, VisSurface s) {
    return textureGrad(u_material_textures, vec3(s.uv, float(layer)), s.duv_dx, s.duv_dy);
}

// The material's textures applied to a G-buffer texel as gbuffer_lambert.frag / gbuffer_pbr.frag apply
// theirs (Lambert: base colour only).
void vis_apply_textures(inout GBufferTexel g, uint object, VisSurface s) {
    ivec4 slots = material_layers[2u * object];
    int emissive = material_layers[2u * object + 1u].x;
    if (slots.x >= 0) g.albedo.rgb = clamp(g.albedo.rgb * vis_texel(slots.x, s).rgb, 0.0, 1.0);
    if (g.material != uint(MATERIAL_PBR)) return;
    if (slots.y >= 0) {
        vec4 mr = vis_texel(slots.y, s);
        g.normal.w = clamp(g.normal.w * mr.g, 0.0, 1.0);
        g.albedo.a = clamp(g.albedo.a * mr.b, 0.0, 1.0);
    }
    if (slots.w >= 0) g.emissive.a = clamp(vis_texel(slots.w, s).r, 0.0, 1.0);
    if (emissive >= 0) g.emissive.rgb = max(g.emissive.rgb * vis_texel(emissive, s).rgb, vec3(0.0));
    if (slots.z >= 0) {
        vec3 t = vis_texel(slots.z, s).xyz * 2.0 - 1.0;
        g.normal.xyz = perturb_normal_grad(g.normal.xyz, s.dp_dx, s.dp_dy, s.duv_dx, s.duv_dy, t);
    }
}
#endif
