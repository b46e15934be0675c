#version 430 core
// Step 2: the diffuse irradiance E(N) = integral of L(w) cos(theta) over the hemisphere around N, by a
// Riemann sum over the hemisphere's azimuth and elevation (u_steps of each), read from the environment
// cube's blurrier levels (no aliasing of a fine map into a 32x32 face).
#include "lib/ibl.glsl"
#include "face.glsl"
uniform samplerCube u_environment;
uniform int u_steps;
out vec4 o_color;
void main() {
    vec3 N = face_direction();
    vec3 up = abs(N.y) < 0.999 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
    vec3 T = normalize(cross(up, N));
    vec3 B = cross(N, T);
    float lod = max(log2(float(textureSize(u_environment, 0).x) / 16.0), 0.0);
    vec3 sum = vec3(0.0);
    for (int i = 0; i < u_steps; ++i) {
        float phi = 2.0 * IBL_PI * (float(i) + 0.5) / float(u_steps);
        for (int j = 0; j < u_steps; ++j) {
            float theta = 0.5 * IBL_PI * (float(j) + 0.5) / float(u_steps);
            vec3 L = cos(theta) * N + sin(theta) * (cos(phi) * T + sin(phi) * B);
            sum += textureLod(u_environment, L, lod).rgb * cos(theta) * sin(theta);
        }
    }
    // d(omega) = sin(theta) d(theta) d(phi): the sum times (pi/2 / steps) (2 pi / steps) is E, the integral
    o_color = vec4(sum * (IBL_PI * IBL_PI / float(u_steps * u_steps)), 1.0);
}
