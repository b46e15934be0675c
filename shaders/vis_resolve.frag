#version 430 core
// Visibility buffer -> the G-buffer targets the raster path writes (lib/gbuffer_out.glsl) and the depth,
// as a fullscreen fragment pass (lib/vis_gbuffer.glsl has the per-pixel work; vis_resolve.comp is the
// compute form, for devices where the raster back-end is the expensive part).
#include "lib/vis_gbuffer.glsl"
#include "lib/gbuffer_out.glsl"

void main() {
    GBufferTexel g;
    if (!vis_gbuffer_texel(uvec2(gl_FragCoord.xy), g)) {
        // the background: every target 0 and the far depth, what the raster path's cleared targets hold
        // (discarded, the dont_care targets kept whatever memory they had: garbage AOVs on NVIDIA)
        gl_FragDepth = 1.0;
        o_position = vec4(0.0);
        o_velocity = vec2(0.0);
        o_normal = vec4(0.0);
        o_albedo = vec4(0.0);
        o_emissive = vec4(0.0);
        o_reflectivity = 0.0;
        o_material = 0u;
        return;
    }
    gl_FragDepth = g.depth;
    o_position = gbuffer_position_value(g.view_pos);
    o_velocity = gbuffer_velocity(g.view_pos);
    o_normal = g.normal;
    o_albedo = g.albedo;
    o_emissive = g.emissive;
    o_reflectivity = g.reflectivity;
    o_material = g.material;
}
