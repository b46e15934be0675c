#version 430 core
// Visibility buffer -> the G-buffer targets the raster path writes (lib/gbuffer_out.glsl) and the depth,
// as a fullscreen fragment pass (lib/vis_gbuffer.glsl has the per-pixel work; vis_resolve.comp is the
// compute form, for devices where the raster back-end is the expensive part).
#include "lib/vis_gbuffer.glsl"
#include "lib/gbuffer_out.glsl"

void main() {
    GBufferTexel g;
    if (!vis_gbuffer_texel(uvec2(gl_FragCoord.xy), g)) discard;
    gl_FragDepth = g.depth;
    o_position = gbuffer_position_value(g.view_pos);
    o_velocity = gbuffer_velocity(g.view_pos);
    o_normal = g.normal;
    o_albedo = g.albedo;
    o_emissive = g.emissive;
    o_reflectivity = g.reflectivity;
    o_material = g.material;
}
