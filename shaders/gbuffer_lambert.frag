#version 430 core
// Lambert G-buffer: albedo (times the base-colour texture when the material has one).
#include "lib/objects.glsl"
#include "lib/gbuffer_out.glsl"

uniform sampler2D u_tex_base_color;   // bound by the executor per material (sRGB, decoded by GL)
// TEX_* bits of the draw's texture set, set by the executor per draw: uniform, so the texture branches
// are too (a per-object flag from the SSBO would make llvmpipe sample every texture under a mask)
uniform uint u_texture_flags;

in vec3 v_view_pos;
in vec3 v_view_normal;
in vec2 v_uv;
flat in uint v_object;

void main() {
    ObjectData o = objects[v_object];
    uint flags = u_texture_flags;
    vec3 albedo = o.albedo_id.rgb;
    if ((flags & uint(TEX_BASE_COLOR)) != 0u) albedo *= texture(u_tex_base_color, v_uv).rgb;
    vec3 n = facing_normal(v_view_normal, v_view_pos);
    o_position = gbuffer_position_value(v_view_pos);
    o_velocity = gbuffer_velocity(v_view_pos);
    o_normal = vec4(n, 1.0);
    o_albedo = vec4(clamp(albedo, 0.0, 1.0), 0.0);
    o_emissive = vec4(0.0, 0.0, 0.0, 1.0);
    o_reflectivity = 0.0;
    o_material = uint(MATERIAL_LAMBERT);
}
