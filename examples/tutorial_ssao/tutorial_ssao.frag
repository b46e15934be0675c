#version 430 core
// For each kernel sample: orient it into the surface's hemisphere (TBN from the normal and a noise
// vector), project it, and count it occluded where the position buffer's surface there is in front of
// it (by more than the bias), weighted down when that surface is farther than the radius (a range check).
uniform sampler2D g_position;
uniform sampler2D g_normal;
uniform sampler2D tex_noise;
uniform vec3 u_samples[64];
uniform mat4 projection;
uniform float radius;
uniform float bias;
uniform int kernel_size;
layout(location = 0) out float occlusion_out;

void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    vec4 pos = texelFetch(g_position, px, 0);
    if (pos.w == 0.0) { occlusion_out = 1.0; return; }   // background: open
    vec3 frag_pos = pos.xyz;
    vec3 n = normalize(texelFetch(g_normal, px, 0).xyz);
    vec3 random_vec = texelFetch(tex_noise, px % 4, 0).xyz;
    vec3 tangent = random_vec - n * dot(random_vec, n);
    float tl = length(tangent);
    tangent = tl > 1e-4 ? tangent / tl : normalize(abs(n.x) < 0.9 ? cross(n, vec3(1, 0, 0)) : cross(n, vec3(0, 1, 0)));
    mat3 tbn = mat3(tangent, cross(n, tangent), n);
    vec2 size = vec2(textureSize(g_position, 0));
    float occlusion = 0.0;
    for (int i = 0; i < kernel_size; ++i) {
        vec3 sample_pos = frag_pos + tbn * u_samples[i] * radius;
        vec4 offset = projection * vec4(sample_pos, 1.0);
        vec2 uv = offset.xy / offset.w * 0.5 + 0.5;
        vec4 hit = texelFetch(g_position, clamp(ivec2(uv * size), ivec2(0), ivec2(size) - 1), 0);
        if (hit.w == 0.0) continue;   // nothing there: not occluded
        float range = smoothstep(0.0, 1.0, radius / max(abs(frag_pos.z - hit.z), 1e-6));
        occlusion += (hit.z >= sample_pos.z + bias ? 1.0 : 0.0) * range;
    }
    occlusion_out = 1.0 - occlusion / float(max(kernel_size, 1));
}
