#version 430 core
// README example: shade by depth and material, add the optional glow.
#include "lib/frame.glsl"
uniform sampler2D u_position;
uniform usampler2D u_material;
#ifdef HAS_U_GLOW
uniform sampler2D u_glow;
#endif
in vec2 v_uv;
out vec4 o_color;
void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    uint m = texelFetch(u_material, px, 0).r;
    vec3 c = m == 0u ? u_background.rgb : vec3(1.0 / (1.0 + 0.2 * texelFetch(u_position, px, 0).w));
#ifdef HAS_U_GLOW
    c += 0.5 * texture(u_glow, v_uv).rgb;
#endif
    o_color = vec4(c, 1.0);
}
