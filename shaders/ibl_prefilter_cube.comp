#version 430 core
// Once per plan, one mip a copy: the environment cube prefiltered with GGX (alpha = roughness^2) at
// roughness u_roughness into one mip level of the prefiltered cube (its chain is the roughness
// ladder: level k is roughness k / (IBL_LEVELS - 1)), as ibl_prefilter.comp does for the stacked
// equirectangular levels: split-sum N = V = R, IBL_SAMPLES Hammersley samples of the half vector weighted
// by N.L, each read from the environment cube's mip whose texel covers the sample's solid angle
// (Krivanek & Colbert 2008). Roughness 0 is the mirror: the environment at this level's resolution.
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
#include "lib/ibl.glsl"
#include "lib/cube.glsl"
uniform samplerCube u_env;   // with its mip chain
layout(rgba16f) uniform writeonly imageCube u_out;
uniform float u_roughness;

vec2 hammersley(uint i, uint n) {
    uint b = bitfieldReverse(i);
    return vec2((float(i) + 0.5) / float(n), float(b) * 2.3283064365386963e-10);
}

void main() {
    ivec3 p = ivec3(gl_GlobalInvocationID);
    int size = imageSize(u_out).x;
    if (p.x >= size || p.y >= size || p.z > 5) return;
    vec3 N = cube_dir(p.z, (vec2(p.xy) + 0.5) / float(size));
    float env = float(textureSize(u_env, 0).x);
    if (u_roughness <= 0.0) {
        imageStore(u_out, p, vec4(textureLod(u_env, N, max(log2(env / float(size)), 0.0)).rgb, 1.0));
        return;
    }
    float a = u_roughness * u_roughness;
    vec3 up = abs(N.y) < 0.999 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
    vec3 T = normalize(cross(up, N));
    vec3 B = cross(N, T);
    float texel_solid_angle = 4.0 * IBL_PI / (6.0 * env * env);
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
        float sample_solid_angle = 1.0 / (float(IBL_SAMPLES) * max(D / 4.0, 1e-8));
        float lod = max(0.5 * log2(sample_solid_angle / texel_solid_angle) + 1.0, 0.0);
        sum += textureLod(u_env, L, lod).rgb * NoL;
        weight += NoL;
    }
    imageStore(u_out, p, vec4(sum / max(weight, 1e-8), 1.0));
}
