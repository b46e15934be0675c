#version 430 core
// Once per plan: the environment prefiltered with GGX (alpha = roughness^2) for IBL_LEVELS roughness
// levels (level k: roughness k / (IBL_LEVELS - 1)), stacked in one texture. Split-sum assumption
// N = V = R; IBL_SAMPLES Hammersley samples of the GGX half vector, weighted by N.L; filtered importance
// sampling (Krivanek & Colbert 2008): each sample reads the environment's mip whose texel covers the
// sample's solid angle, which removes the fireflies of bright small sources. Level 0 is the mirror.
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
#include "lib/ibl.glsl"
uniform sampler2D u_environment;   // mipmapped
layout(rgba32f) uniform writeonly image2D u_out;  // float32: a bright sun stays unclipped at every level

vec2 hammersley(uint i, uint n) {
    uint b = bitfieldReverse(i);
    return vec2((float(i) + 0.5) / float(n), float(b) * 2.3283064365386963e-10);
}

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(u_out);
    if (any(greaterThanEqual(p, size))) return;
    int h = size.y / IBL_LEVELS;
    int level = p.y / h;
    vec2 uv = (vec2(p.x, p.y - level * h) + 0.5) / vec2(size.x, h);
    vec3 N = env_dir(uv);
    if (level == 0) { imageStore(u_out, p, vec4(textureLod(u_environment, uv, 0.0).rgb, 1.0)); return; }
    float roughness = float(level) / float(IBL_LEVELS - 1);
    float a = roughness * roughness;
    vec3 up = abs(N.y) < 0.999 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
    vec3 T = normalize(cross(up, N));
    vec3 B = cross(N, T);
    ivec2 env = textureSize(u_environment, 0);
    float texel_solid_angle = 4.0 * IBL_PI / float(env.x * env.y);
    vec3 sum = vec3(0.0);
    float weight = 0.0;
    for (uint i = 0u; i < uint(IBL_SAMPLES); ++i) {
        vec2 xi = hammersley(i, uint(IBL_SAMPLES));
        float cos_h = sqrt((1.0 - xi.y) / (1.0 + (a * a - 1.0) * xi.y));
        float sin_h = sqrt(max(1.0 - cos_h * cos_h, 0.0));
        float ph = 2.0 * IBL_PI * xi.x;
        vec3 H = T * (sin_h * cos(ph)) + B * (sin_h * sin(ph)) + N * cos_h;
        vec3 L = 2.0 * dot(N, H) * H - N;
        float NoL = dot(N, L);
        if (NoL <= 0.0) continue;
        float d = (cos_h * cos_h) * (a * a - 1.0) + 1.0;
        float D = a * a / (IBL_PI * d * d);
        float pdf = D / 4.0;   // D (N.H) / (4 V.H) with N = V
        float sample_solid_angle = 1.0 / (float(IBL_SAMPLES) * max(pdf, 1e-8));
        // no +1 bias (Krivanek's): the blurrier mip lost up to 3 % of the environment's energy at roughness 1
        float lod = max(0.5 * log2(sample_solid_angle / texel_solid_angle), 0.0);
        sum += textureLod(u_environment, env_uv(L), lod).rgb * NoL;
        weight += NoL;
    }
    imageStore(u_out, p, vec4(sum / max(weight, 1e-8), 1.0));
}
