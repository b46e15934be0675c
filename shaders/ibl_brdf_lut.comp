#version 430 core
// Once per plan: the split sum's second factor, integral of the GGX BRDF (alpha = roughness^2, Smith
// with Schlick's k = alpha / 2 as Karis uses for IBL, Schlick's (1 - v.h)^5 Fresnel) over the hemisphere
// as F0 * A + B: x = N.V, y = roughness (texel centres), IBL_LUT_SAMPLES importance samples.
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
layout(rg16f) uniform writeonly image2D u_lut;
const float PI_LUT = 3.14159265358979;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(u_lut);
    if (any(greaterThanEqual(p, size))) return;
    float NoV = max((float(p.x) + 0.5) / float(size.x), 1e-4);
    float roughness = (float(p.y) + 0.5) / float(size.y);
    float a = roughness * roughness;
    float k = a / 2.0;
    vec3 V = vec3(sqrt(1.0 - NoV * NoV), 0.0, NoV);
    float A = 0.0, B = 0.0;
    for (uint i = 0u; i < uint(IBL_LUT_SAMPLES); ++i) {
        vec2 xi = vec2((float(i) + 0.5) / float(IBL_LUT_SAMPLES), float(bitfieldReverse(i)) * 2.3283064365386963e-10);
        float cos_h = sqrt((1.0 - xi.y) / (1.0 + (a * a - 1.0) * xi.y));
        float sin_h = sqrt(max(1.0 - cos_h * cos_h, 0.0));
        float ph = 2.0 * PI_LUT * xi.x;
        vec3 H = vec3(sin_h * cos(ph), sin_h * sin(ph), cos_h);
        vec3 L = 2.0 * dot(V, H) * H - V;
        float NoL = L.z, NoH = H.z, VoH = max(dot(V, H), 0.0);
        if (NoL <= 0.0) continue;
        float G = (NoV / (NoV * (1.0 - k) + k)) * (NoL / (NoL * (1.0 - k) + k));
        float G_vis = G * VoH / max(NoH * NoV, 1e-8);
        float Fc = pow(1.0 - VoH, 5.0);
        A += (1.0 - Fc) * G_vis;
        B += Fc * G_vis;
    }
    imageStore(u_lut, p, vec4(A, B, 0.0, 0.0) / float(IBL_LUT_SAMPLES));
}
