#version 430 core
#include "lib/objects.glsl"
#include "lib/gbuffer_out.glsl"

in vec3 v_view_pos;
in vec3 v_view_normal;
in vec2 v_uv;
flat in uint v_object;

void main() {
    ObjectData o = objects[v_object];
    vec3 n = facing_normal(v_view_normal, v_view_pos);
    o_position = vec4(v_view_pos, -v_view_pos.z);
    o_normal = vec4(n, 1.0);
    o_albedo = vec4(clamp(o.albedo_id.rgb, 0.0, 1.0), 0.0);
    o_emissive = vec4(0.0, 0.0, 0.0, 1.0);
    o_material = uint(MATERIAL_LAMBERT);
}
