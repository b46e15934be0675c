#version 430 core
// README example: shade by depth and material, add the optional glow.
#include "lib/frame.glsl"
uniform sampler2D u_position;   // the depth buffer: lib/gbuffer_position.glsl rebuilds linear depth
uniform usampler2D u_material;
#include "lib/gbuffer_position.glsl"
#ifdef HAS_U_GLOW
uniform sampler2D u_glow;
#endif
in vec2 v_uv;
out vec4 o_color;
void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    float z = load_depth(u_position, px);   // 0 on background
    uint m = texelFetch(u_material, px, 0).r;
    vec3 c = z > 0.0 ? vec3(1.0 / (1.0 + 0.2 * z)) * (m == uint(MATERIAL_LAMBERT) ? 1.0 : 0.5) : u_background.rgb;
#ifdef HAS_U_GLOW
    c += 0.5 * texture(u_glow, v_uv).rgb;
#endif
    o_color = vec4(c, 1.0);
}
