// Screen-space reflections, view space throughout (shared by ssr.frag and ssr.comp).
// For a reflective pixel: R = reflect(V, N); march P + t R in SSR_STEPS equal steps up to
// SSR_MAX_DISTANCE, projecting each point and comparing its depth with the G-buffer's linear depth;
// the first point behind the surface by less than SSR_THICKNESS is a hit, refined by SSR_REFINE
// bisection steps. The reflected radiance (the lit image at the hit) is weighted by the PBR Fresnel
// F(n.v) (spherical-Gaussian Schlick, F0 = mix(0.04, albedo, metallic)) and the reflectivity, and
// faded: at the screen edges, for rays towards the camera, with distance, and with roughness.
#ifndef RGRAPH_SSR_GLSL
#define RGRAPH_SSR_GLSL
#ifndef SSR_TRACE_HIZ
#define SSR_TRACE_HIZ 0
#endif
#include "lib/frame.glsl"
#include "lib/gbuffer_position.glsl"

uniform sampler2D u_position;   // view-space P, w = linear depth (0 = background)
uniform sampler2D u_normal;     // view-space N, w = roughness
uniform sampler2D u_albedo;     // albedo, a = metallic
uniform sampler2D u_reflect;    // reflectivity
uniform sampler2D u_lit;        // the lit image to reflect
#ifdef HAS_U_AMBIENT_SPECULAR
uniform sampler2D u_ambient_specular;   // the composition's occluded ambient specular at each pixel
#endif

vec2 ssr_project(vec3 Q, out bool ok) {
    vec4 clip = u_proj * vec4(Q, 1.0);
    ok = clip.w > 1e-6;
    vec2 uv = clip.xy / max(clip.w, 1e-6) * 0.5 + 0.5;
    ok = ok && all(greaterThanEqual(uv, vec2(0.0))) && all(lessThan(uv, vec2(1.0)));
    return uv;
}

// depth difference (ray behind the surface > 0) at ray point Q; 'valid' false off screen/background
float ssr_depth_delta(vec3 Q, vec2 size, out bool valid, out ivec2 px) {
    bool ok;
    vec2 uv = ssr_project(Q, ok);
    px = ivec2(uv * size);
    valid = false;
    if (!ok) return 0.0;
    float scene = load_depth(u_position, px);
    if (!(scene > 0.0)) return -1e30;          // background: the ray passes in front of nothing
    valid = true;
    return -Q.z - scene;
}

// ray-march steps taken at this pixel (what ssr.comp writes to u_steps for the Hi-Z study)
int g_ssr_steps = 0;

// The linear march: SSR_STEPS equal steps along R from P up to SSR_MAX_DISTANCE, the first step behind a
// surface bisected SSR_REFINE times; the distance along R of the hit, or -1.
float ssr_trace_linear(vec3 P, vec3 R, ivec2 px, vec2 size, float depth) {
    float step_len = SSR_MAX_DISTANCE / float(SSR_STEPS);
    // start half a step out, off the surface, to avoid self-hits
    float t_prev = max(step_len * 0.5, 1e-3 * depth);
    for (int i = 1; i <= SSR_STEPS; ++i) {
        ++g_ssr_steps;
        float t = t_prev + step_len;
        bool valid;
        ivec2 hp;
        bool on_screen;
        ssr_project(P + R * t, on_screen);
        if (!on_screen) break;                           // left the screen: no hit
        float d = ssr_depth_delta(P + R * t, size, valid, hp);
        // within two pixels of the origin the depth buffer cannot tell the ray from its own surface
        bool near_origin = all(lessThanEqual(abs(hp - px), ivec2(2)));
        if (valid && d > 0.0 && !near_origin) {
            // the ray crossed behind a surface between t_prev and t: bisect to the crossing
            float a = t_prev, b = t;
            for (int k = 0; k < SSR_REFINE; ++k) {
                float mid = 0.5 * (a + b);
                bool v2;
                ivec2 hp2;
                float dm = ssr_depth_delta(P + R * mid, size, v2, hp2);
                if (v2 && dm > 0.0) b = mid; else a = mid;
            }
            bool v3;
            ivec2 hp3;
            float db = ssr_depth_delta(P + R * b, size, v3, hp3);
            if (v3 && db < SSR_THICKNESS) return b;
            // otherwise it passed behind an object thicker than the test: keep marching
        }
        t_prev = t;
    }
    return -1.0;
}

#if SSR_TRACE_HIZ
uniform sampler2D u_hiz;  // the nearest linear depth over each cell, SSR_HIZ_LEVELS levels (1e30: background)

// The ray's positive view depth at screen parameter s (perspective-correct: Q and 1/w interpolate linearly).
float ssr_depth_at(vec3 Qk0, vec3 Qk1, float k0, float k1, float s) {
    return -mix(Qk0.z, Qk1.z, s) / mix(k0, k1, s);
}

// The hierarchical march (Uludag, "Hi-Z Screen-Space Cone-Traced Reflections", GPU Pro 5): the ray in
// screen space from P to P + SSR_MAX_DISTANCE R (clipped at the near plane), cell by cell of the Hi-Z
// pyramid: where the ray stays in front of a cell's nearest surface it skips the whole cell and climbs a
// level (twice the stride), else it descends, down to one pixel, where the thickness test decides. The
// distance along R of the hit, or -1.
float ssr_trace_hiz(vec3 P, vec3 R, ivec2 px, vec2 size) {
    float L = SSR_MAX_DISTANCE;
    float near = u_clip.x;
    if (P.z + R.z * L > -near) L = (-near - P.z) / R.z * 0.999;   // towards the camera: stop at the near plane
    vec3 E = P + R * L;
    vec4 H0 = u_proj * vec4(P, 1.0), H1 = u_proj * vec4(E, 1.0);
    if (!(H0.w > 0.0) || !(H1.w > 0.0)) return -1.0;
    float k0 = 1.0 / H0.w, k1 = 1.0 / H1.w;
    vec2 S0 = (H0.xy * k0 * 0.5 + 0.5) * size, S1 = (H1.xy * k1 * 0.5 + 0.5) * size;
    vec3 Qk0 = P * k0, Qk1 = E * k1;
    vec2 D = S1 - S0;
    float len = max(abs(D.x), abs(D.y));
    if (len < 1.0) return -1.0;
    vec2 inv_d = vec2(abs(D.x) > 1e-6 ? 1.0 / D.x : 1e30, abs(D.y) > 1e-6 ? 1.0 / D.y : 1e30);
    float s = 2.5 / len;   // within two pixels of the origin the depth buffer cannot tell the ray from its own surface
    int level = 0;
    for (int i = 0; i < SSR_HIZ_STEPS && s <= 1.0; ++i) {
        ++g_ssr_steps;
        vec2 pos = S0 + D * s;
        if (any(lessThan(pos, vec2(0.0))) || any(greaterThanEqual(pos, size))) return -1.0;
        float cell = exp2(float(level));
        vec2 c = floor(pos / cell);
        vec2 bound = (c + step(0.0, D)) * cell;
        vec2 ts = (bound - pos) * inv_d;
        float s_exit = s + max(min(ts.x, ts.y), 0.0) + 0.01 / len;
        float z_in = ssr_depth_at(Qk0, Qk1, k0, k1, s);
        float z_out = ssr_depth_at(Qk0, Qk1, k0, k1, min(s_exit, 1.0));
        float nearest = texelFetch(u_hiz, ivec2(c), level).r;
        if (max(z_in, z_out) < nearest) {   // in front of everything in the cell: skip it, stride up
            s = s_exit;
            level = min(level + 1, SSR_HIZ_LEVELS - 1);
            continue;
        }
        if (level > 0) { --level; continue; }   // something in the cell may be in front: look closer
        if (max(z_in, z_out) - nearest < SSR_THICKNESS) {   // at one pixel, behind its surface by less than the thickness
            vec3 Q = mix(Qk0, Qk1, s) / mix(k0, k1, s);
            return length(Q - P);
        }
        s = s_exit;   // behind a thicker object: pass it
    }
    return -1.0;
}
#endif

vec4 ssr_at(ivec2 px) {
    float refl = texelFetch(u_reflect, px, 0).r;
    vec4 pos = load_position(u_position, px);
    if (!(refl > 0.0) || !(pos.w > 0.0)) return vec4(0.0);
    vec4 nr = texelFetch(u_normal, px, 0);
    float roughness = nr.w;
    float rough_fade = 1.0 - smoothstep(SSR_ROUGHNESS_FADE_START, SSR_ROUGHNESS_CUTOFF, roughness);
    if (rough_fade <= 0.0) return vec4(0.0);
    vec3 P = pos.xyz;
    float n2 = dot(nr.xyz, nr.xyz);
    if (!(n2 > 1e-12)) return vec4(0.0);
    vec3 N = nr.xyz * inversesqrt(n2);
    vec3 V = P * inversesqrt(max(dot(P, P), 1e-24));   // from the eye to the point
    vec3 R = reflect(V, N);
    // rays towards the camera (R.z > 0 in view space) leave the depth buffer's knowledge: fade them
    float toward_fade = 1.0 - smoothstep(0.0, SSR_TOWARD_CAMERA_FADE, R.z);
    if (toward_fade <= 0.0) return vec4(0.0);
    vec2 size = vec2(textureSize(u_position, 0));
#if SSR_TRACE_HIZ
    float hi = ssr_trace_hiz(P, R, px, size);
#else
    float hi = ssr_trace_linear(P, R, px, size, pos.w);
#endif
    if (hi < 0.0) return vec4(0.0);
    bool ok;
    vec2 uv = ssr_project(P + R * hi, ok);
    if (!ok) return vec4(0.0);
    vec3 radiance = max(texelFetch(u_lit, ivec2(uv * size), 0).rgb, vec3(0.0));
    vec2 edge = min(uv, 1.0 - uv);
    float edge_fade = smoothstep(0.0, SSR_EDGE_FADE, min(edge.x, edge.y));
    float dist_fade = 1.0 - smoothstep(0.5 * SSR_MAX_DISTANCE, SSR_MAX_DISTANCE, hi);
    vec4 am = texelFetch(u_albedo, px, 0);
    vec3 F0 = mix(vec3(0.04), am.rgb, am.a);
    float NoV = clamp(dot(N, -V), 1e-4, 1.0);
    vec3 F = F0 + (1.0 - F0) * exp2((-5.55473 * NoV - 6.98316) * NoV);
    float w = refl * rough_fade * toward_fade * edge_fade * dist_fade;
    vec3 result = radiance * F * w;
    if (any(isnan(result)) || any(isinf(result))) return vec4(0.0);
    // The apply pass adds result and takes out replaced x the ambient specular (the hit hides the
    // ambient's mirror image). Bounded here, where the lit value is known: never more taken out than
    // the pixel holds (negative lights, clamps, rounding), nothing pushed past HDR_MAX.
    vec3 lit = max(texelFetch(u_lit, px, 0).rgb, vec3(0.0));
    float replaced = w;
#ifdef HAS_U_AMBIENT_SPECULAR
    vec3 amb = max(texelFetch(u_ambient_specular, px, 0).rgb, vec3(0.0));
    for (int c = 0; c < 3; ++c)
        if (amb[c] > 0.0) replaced = min(replaced, (lit[c] + result[c]) / amb[c] * 0.9999);
    replaced = max(replaced, 0.0);
#else
    vec3 amb = vec3(0.0);
#endif
#ifdef HDR_MAX
    result = min(result, max(vec3(HDR_MAX) - lit + replaced * amb, vec3(0.0)));
#endif
    return vec4(result, replaced);
}
#endif
