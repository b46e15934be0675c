#version 430 core
// Step 4: the split sum's second factor, (A, B) with F0 * A + B = the GGX BRDF's integral over the
// hemisphere for N.V (x) and roughness (y), Schlick-GGX geometry with k = roughness^2 / 2 (IBL's k).
uniform int u_samples;
in vec2 v_uv;
out vec2 o_ab;
const float PI = 3.14159265358979;

float g1(float NoX, float k) { return NoX / (NoX * (1.0 - k) + k); }

void main() {
    float NoV = max(v_uv.x, 1e-3), roughness = v_uv.y;
    vec3 V = vec3(sqrt(1.0 - NoV * NoV), 0.0, NoV);
    float a2 = roughness * roughness * roughness * roughness;
    float k = roughness * roughness * 0.5;
    vec2 ab = vec2(0.0);
    for (int i = 0; i < u_samples; ++i) {
        vec2 xi = vec2((float(i) + 0.5) / float(u_samples), float(bitfieldReverse(uint(i))) * 2.3283064365386963e-10);
        float c = sqrt((1.0 - xi.y) / (1.0 + (a2 - 1.0) * xi.y));
        float s = sqrt(max(1.0 - c * c, 0.0));
        vec3 H = vec3(cos(2.0 * PI * xi.x) * s, sin(2.0 * PI * xi.x) * s, c);
        vec3 L = reflect(-V, H);
        float NoL = max(L.z, 0.0), NoH = max(H.z, 0.0), VoH = max(dot(V, H), 0.0);
        if (NoL <= 0.0) continue;
        float G_vis = g1(NoV, k) * g1(NoL, k) * VoH / max(NoH * NoV, 1e-6);
        float Fc = pow(1.0 - VoH, 5.0);
        ab += vec2((1.0 - Fc) * G_vis, Fc * G_vis);
    }
    o_ab = ab / float(u_samples);
}
