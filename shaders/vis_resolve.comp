#version 430 core
// Visibility buffer -> the G-buffer as images, one invocation a pixel: the same texels as the fragment
// resolve (lib/vis_gbuffer.glsl), and in place of a hardware depth the position target (linear depth, or
// view position + depth: POSITION_COMPONENTS), which every later pass reads through
// lib/gbuffer_position.glsl. The background stores 0 in every target (what the raster path's cleared
// targets hold there): left as they were, a target held whatever memory it had (an aliased texture's
// texels on NVIDIA: garbage in the albedo AOV's background). Reflectivity and emission are stored only
// where a later pass reads them (optional images: HAS_U_REFLECT_OUT, ...).
// Each pixel's key is left empty once read, and the tile bins' count zero (VIS_EMPTY_AFTER): the next
// frame's rasteriser finds the buffer as a clear pass would leave it (`vis` is carried across frames).
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
#define VIS_EMPTY_AFTER 1
#include "lib/vis_gbuffer.glsl"

layout(NORMAL_FORMAT) uniform writeonly image2D u_normal_out;
layout(rgba8) uniform writeonly image2D u_albedo_out;
layout(r8ui) uniform writeonly uimage2D u_material_out;
layout(POSITION_FORMAT) uniform writeonly image2D u_position_out;
#ifdef HAS_U_REFLECT_OUT
layout(r8) uniform writeonly image2D u_reflect_out;
#endif
#ifdef HAS_U_EMISSIVE_OUT
layout(rgba16f) uniform writeonly image2D u_emissive_out;
#endif
#ifdef HAS_U_VELOCITY_OUT
layout(rg16f) uniform writeonly image2D u_velocity_out;
#include "lib/velocity.glsl"
#endif

void main() {
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(px, ivec2(u_viewport.xy)))) return;
    GBufferTexel g;
    if (!vis_gbuffer_texel(uvec2(px), g)) {
        g.normal = vec4(0.0);
        g.albedo = vec4(0.0);
        g.material = 0u;
        g.reflectivity = 0.0;
        g.emissive = vec4(0.0);
        imageStore(u_position_out, px, vec4(0.0));
        imageStore(u_normal_out, px, g.normal);
        imageStore(u_albedo_out, px, g.albedo);
        imageStore(u_material_out, px, uvec4(0u));
#ifdef HAS_U_REFLECT_OUT
        imageStore(u_reflect_out, px, vec4(0.0));
#endif
#ifdef HAS_U_EMISSIVE_OUT
        imageStore(u_emissive_out, px, vec4(0.0));
#endif
#ifdef HAS_U_VELOCITY_OUT
        imageStore(u_velocity_out, px, vec4(0.0));
#endif
        return;
    }
#if POSITION_COMPONENTS == 1
    imageStore(u_position_out, px, vec4(-g.view_pos.z));
#else
    imageStore(u_position_out, px, vec4(g.view_pos, -g.view_pos.z));
#endif
    imageStore(u_normal_out, px, g.normal);
    imageStore(u_albedo_out, px, g.albedo);
    imageStore(u_material_out, px, uvec4(g.material));
#ifdef HAS_U_REFLECT_OUT
    imageStore(u_reflect_out, px, vec4(g.reflectivity));
#endif
#ifdef HAS_U_EMISSIVE_OUT
    imageStore(u_emissive_out, px, g.emissive);
#endif
#ifdef HAS_U_VELOCITY_OUT
    imageStore(u_velocity_out, px, vec4(gbuffer_velocity(g.view_pos), 0.0, 0.0));
#endif
}
