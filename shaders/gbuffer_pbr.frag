#version 430 core
// PBR G-buffer: the Lambert pass's state, its own fragment shader. glTF metallic-roughness textures:
// baseColor (sRGB, decoded by GL), metallicRoughness (G = roughness, B = metallic), tangent-space
// normal (derivative-based cotangent frame, no tangents needed), occlusion (R), emissive (sRGB).
#include "lib/objects.glsl"
#include "lib/gbuffer_out.glsl"
#include "lib/normal_map.glsl"

uniform sampler2D u_tex_base_color;
uniform sampler2D u_tex_metallic_roughness;
uniform sampler2D u_tex_normal;
uniform sampler2D u_tex_occlusion;
uniform sampler2D u_tex_emissive;
uniform uint u_texture_flags;   // TEX_* bits of the draw's texture set, per draw (see gbuffer_lambert.frag)

in vec3 v_view_pos;
in vec3 v_view_normal;
in vec2 v_uv;
flat in uint v_object;

void main() {
    ObjectData o = objects[v_object];
    uint flags = u_texture_flags;
    vec3 albedo = o.albedo_id.rgb;
    float roughness = o.params.x;
    float metallic = o.params.y;
    vec3 emissive = o.emissive.rgb;
    float occlusion = 1.0;
    if ((flags & uint(TEX_BASE_COLOR)) != 0u) albedo *= texture(u_tex_base_color, v_uv).rgb;
    if ((flags & uint(TEX_METALLIC_ROUGHNESS)) != 0u) {
        vec4 mr = texture(u_tex_metallic_roughness, v_uv);
        roughness *= mr.g;
        metallic *= mr.b;
    }
    if ((flags & uint(TEX_OCCLUSION)) != 0u) occlusion = texture(u_tex_occlusion, v_uv).r;
    if ((flags & uint(TEX_EMISSIVE)) != 0u) emissive *= texture(u_tex_emissive, v_uv).rgb;
    vec3 n = facing_normal(v_view_normal, v_view_pos);
    if ((flags & uint(TEX_NORMAL)) != 0u) {
        vec3 t = texture(u_tex_normal, v_uv).xyz * 2.0 - 1.0;
        n = perturb_normal_grad(n, dFdx(v_view_pos), dFdy(v_view_pos), dFdx(v_uv), dFdy(v_uv), t);
    }
    o_position = gbuffer_position_value(v_view_pos);
    o_velocity = gbuffer_velocity(v_view_pos);
    o_normal = vec4(n, clamp(roughness, 0.0, 1.0));
    o_albedo = vec4(clamp(albedo, 0.0, 1.0), clamp(metallic, 0.0, 1.0));
    o_emissive = vec4(max(emissive, vec3(0.0)), clamp(occlusion, 0.0, 1.0));
    o_reflectivity = clamp(o.params.z, 0.0, 1.0);
    o_material = uint(MATERIAL_PBR);
}
