#version 430 core
// Step 3: the specular part's prefiltered environment, one roughness a mip level of the prefilter cube:
// GGX importance samples of the half vector around N = V = R, weighted by N.L, each read from the
// environment cube's level whose texels are as large as the sample's share of the lobe.
#include "lib/ibl.glsl"
#include "face.glsl"
uniform samplerCube u_environment;
uniform float u_roughness;
uniform int u_samples;
out vec4 o_color;

float radical_inverse(uint bits) {
    return float(bitfieldReverse(bits)) * 2.3283064365386963e-10;
}

void main() {
    vec3 N = face_direction();
    float size = float(textureSize(u_environment, 0).x);
    if (u_roughness <= 0.0) { o_color = vec4(textureLod(u_environment, N, 0.0).rgb, 1.0); return; }
    float a2 = u_roughness * u_roughness * u_roughness * u_roughness;
    vec3 up = abs(N.y) < 0.999 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
    vec3 T = normalize(cross(up, N));
    vec3 B = cross(N, T);
    vec3 sum = vec3(0.0);
    float total = 0.0;
    for (int i = 0; i < u_samples; ++i) {
        vec2 xi = vec2((float(i) + 0.5) / float(u_samples), radical_inverse(uint(i)));
        float c = sqrt((1.0 - xi.y) / (1.0 + (a2 - 1.0) * xi.y));
        float s = sqrt(max(1.0 - c * c, 0.0));
        vec3 H = normalize((cos(2.0 * IBL_PI * xi.x) * T + sin(2.0 * IBL_PI * xi.x) * B) * s + N * c);
        vec3 L = reflect(-N, H);
        float NoL = dot(N, L);
        if (NoL <= 0.0) continue;
        float d = c * c * (a2 - 1.0) + 1.0;
        float pdf = a2 / (IBL_PI * d * d) * 0.25;
        float texels = 0.5 * log2((1.0 / (float(u_samples) * pdf)) / (4.0 * IBL_PI / (6.0 * size * size)));
        sum += textureLod(u_environment, L, max(texels + 1.0, 0.0)).rgb * NoL;
        total += NoL;
    }
    o_color = vec4(sum / max(total, 1e-6), 1.0);
}
