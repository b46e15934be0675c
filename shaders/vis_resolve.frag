#version 430 core
// Visibility buffer -> the G-buffer targets the raster path writes (lib/gbuffer_out.glsl) and the depth.
// Per pixel: the triangle's vertices again, its perspective-correct barycentrics at the pixel centre
// from the triangle itself (homogeneous, lib/visibility.glsl; no screen-space derivatives), then the
// interpolated view position, vertex normal and uv, and the object's material from the Objects table.
// Material textures are not read here: pipelines/visibility.yaml keeps the raster path for textured scenes.
#include "lib/visibility.glsl"
#include "lib/gbuffer_out.glsl"

layout(std430) readonly buffer VisBuffer { uint vis_words[]; };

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

void main() {
    uvec2 px = uvec2(gl_FragCoord.xy);
    uint i = px.y * uint(u_viewport.x) + px.x;
    uint t = vis_words[2u * i];
    if (t == VIS_EMPTY) discard;
    gl_FragDepth = uintBitsToFloat(vis_words[2u * i + 1u]);
    VisTriangle T = vis_triangle(t);
    vec3 b;
    float z;
    vis_sample(T, gl_FragCoord.xy, 0.0, b, z);
    vec3 view_pos = b.x * T.view[0] + b.y * T.view[1] + b.z * T.view[2];
    ObjectData o = objects[T.object];
    vec3 n_obj = b.x * scene_vertex_normal(T.verts.x) + b.y * scene_vertex_normal(T.verts.y)
               + b.z * scene_vertex_normal(T.verts.z);
    vec3 n = vis_facing_normal(mat3(u_view) * (o.normal_matrix * n_obj), T, view_pos);
    o_position = gbuffer_position_value(view_pos);
    if (uint(o.albedo_id.w + 0.5) == uint(MATERIAL_PBR)) {
        o_normal = vec4(n, clamp(o.params.x, 0.0, 1.0));
        o_albedo = vec4(clamp(o.albedo_id.rgb, 0.0, 1.0), clamp(o.params.y, 0.0, 1.0));
        o_emissive = vec4(max(o.emissive.rgb, vec3(0.0)), 1.0);
        o_reflectivity = clamp(o.params.z, 0.0, 1.0);
        o_material = uint(MATERIAL_PBR);
    } else {
        o_normal = vec4(n, 1.0);
        o_albedo = vec4(clamp(o.albedo_id.rgb, 0.0, 1.0), 0.0);
        o_emissive = vec4(0.0, 0.0, 0.0, 1.0);
        o_reflectivity = 0.0;
        o_material = uint(MATERIAL_LAMBERT);
    }
}
