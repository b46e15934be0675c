// Screen-space directional occlusion with one indirect bounce (Ritschel, Grosch & Seidel, I3D 2009),
// on the SSAO kernel, noise and occlusion test of lib/ssao.glsl. For each receiver:
//  - every unoccluded sample direction w_i adds to a 2-band SH of the visibility, so the composition
//    can weight each light's direct contribution by how visible its direction is (many lights stay
//    cheap: the samples are taken once, not per light);
//  - every occluded sample's surface point Q acts as a small diffuse sender of area pi r^2 / N:
//    E_ind += L_direct(Q) * A * max(n_Q . t, 0) * max(n_P . -t, 0) / max(d^2, (DSSAO_MIN_DIST r)^2).
// Defines: the SSAO ones, plus DSSAO_MIN_DIST (the sender distance clamp, in units of the radius).
#ifndef RGRAPH_DSSAO_GLSL
#define RGRAPH_DSSAO_GLSL
#include "lib/ssao.glsl"
#include "lib/sh.glsl"

uniform sampler2D u_direct;   // outgoing direct diffuse radiance of every pixel (the senders)

void dssao_at(ivec2 px, out vec4 vis, out vec3 bounce) {
    SsaoFrame f;
    vis = vec4(1.0, 0.0, 0.0, 0.0);
    bounce = vec3(0.0);
    if (!ssao_frame(px, f)) return;
    vec3 P = f.P, N = f.N;
    const float PI_ = 3.14159265358979;
    float area = PI_ * SSAO_RADIUS * SSAO_RADIUS / float(SSAO_SAMPLES);
    float min_d2 = (DSSAO_MIN_DIST * SSAO_RADIUS) * (DSSAO_MIN_DIST * SSAO_RADIUS);
    float mean = 0.0;
    vec3 band1 = vec3(0.0);
    for (int i = 0; i < SSAO_SAMPLES; ++i) {
        vec3 S;
        ivec2 hit;
        float occ = ssao_sample(i, f, S, hit);
        vec3 w = safe_unit(S - P, N);
        mean += 1.0 - occ;
        band1 += (1.0 - occ) * w.yzx;
        if (occ > 0.0) {
            vec3 Q = load_position(u_position, hit).xyz;
            vec3 NQ = safe_unit(texelFetch(u_normal, hit, 0).xyz, -w);
            vec3 Lq = max(texelFetch(u_direct, hit, 0).rgb, vec3(0.0));
            vec3 d = P - Q;
            float dd = dot(d, d);
            vec3 t = dd > 1e-12 ? d * inversesqrt(dd) : N;
            float cs = max(dot(NQ, t), 0.0);
            float cr = max(dot(N, -t), 0.0);
            bounce += occ * Lq * (area * cs * cr / max(dd, min_d2));
        }
    }
    vis = vec4(mean / float(SSAO_SAMPLES), band1 * (SH_TWO_PI * SH_Y1 / float(SSAO_SAMPLES)));
}
#endif
