#version 430 core
// Lambert from one point light given in world space (moved to view space here, as tutorials do),
// plus ambient light times the blurred occlusion.
uniform sampler2D g_position;
uniform sampler2D g_normal;
uniform sampler2D g_albedo;
uniform sampler2D ssao;
uniform mat4 view;
uniform vec3 light_position;   // world space
uniform vec3 light_color;
uniform float light_intensity;
uniform vec3 ambient;
layout(location = 0) out vec4 frag_color;

void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    vec4 pos = texelFetch(g_position, px, 0);
    if (pos.w == 0.0) { frag_color = vec4(0.0, 0.0, 0.0, 1.0); return; }
    vec3 n = texelFetch(g_normal, px, 0).xyz;
    vec3 albedo = texelFetch(g_albedo, px, 0).rgb;
    float ao = texelFetch(ssao, px, 0).r;
    vec3 to_light = (view * vec4(light_position, 1.0)).xyz - pos.xyz;
    float d2 = max(dot(to_light, to_light), 1e-4);
    vec3 l = to_light * inversesqrt(d2);
    vec3 diffuse = albedo / 3.14159265 * light_color * light_intensity * max(dot(n, l), 0.0) / d2;
    frag_color = vec4(diffuse + ambient * albedo * ao, 1.0);
}
