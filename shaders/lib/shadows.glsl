#ifndef RGRAPH_SHADOWS_GLSL
#define RGRAPH_SHADOWS_GLSL
// Shadow-map visibility of light i at a view-space point, for the compositions
// (pipelines/fragments/shadows.yaml). A directional light's maps (its cascades) are slots of one depth
// atlas: shadow view v is slot (v % u_shadow_columns, v / u_shadow_columns), u_shadow_slot texels a side,
// its matrix u_light_views[v]. A point light's six faces are one cube of a cube-map array
// (u_lights[i].views.w is its cube), looked up by the direction from the light: the six faces share one
// perspective projection, so the depth to compare with follows from the major-axis distance alone, the
// same on every face, and a PCF kernel that crosses a cube edge reads the next face (seamless cubes).
// The lookup point is pushed off the surface by the scene's per-light settings (u_lights[i].shadow: bias
// along the light and normal bias, both in shadow-map texels at that point, so they hold at any
// resolution and distance) and filtered over pcf x pcf comparisons, each bilinear (hardware PCF); in the
// atlas the kernel is clamped inside the slot so no neighbour's map bleeds in.
#include "lib/frame.glsl"

#include "lib/shadow_params.glsl"
#ifdef HAS_U_SHADOW_ATLAS
uniform sampler2DShadow u_shadow_atlas;
#endif
#ifdef HAS_U_SHADOW_CUBES
uniform samplerCubeArrayShadow u_shadow_cubes;
#endif

// The lookup offsets: normal bias across the surface, bias towards the light, both in texels at P.
vec3 shadow_offset(int i, vec3 N, vec3 L, float texel) {
    Light li = u_lights[i];
    float cos_t = clamp(dot(N, L), 0.0, 1.0);
    float sin_t = sqrt(max(1.0 - cos_t * cos_t, 0.0));
    float bias = u_shadow_override.y >= 0.0 ? u_shadow_override.y : li.shadow.y;
    float normal_bias = u_shadow_override.z >= 0.0 ? u_shadow_override.z : li.shadow.z;
    return N * (normal_bias * texel * sin_t) + L * (bias * texel);
}

// How the window depth of the receiver's plane (normal N at the lookup point, view space) changes per unit
// of the light's NDC x and y, for an orthographic light (exact there: its projection is linear): the plane's
// tangents taken to light clip space, the depth change solved for. Capped at a slope of tan 87 deg in the
// light's own units (params: world extent x, y, near, far), where a near-grazing plane's gradient would
// push the far taps past real occluders; times 2 for one texel (the caller divides by the resolution).
vec2 receiver_slope(mat3 to_clip, vec3 N, vec4 params) {
    vec3 t1 = normalize(abs(N.x) < 0.9 ? cross(N, vec3(1.0, 0.0, 0.0)) : cross(N, vec3(0.0, 1.0, 0.0)));
    vec3 a = to_clip * t1, b = to_clip * cross(N, t1);
    float det = a.x * b.y - a.y * b.x;
    if (abs(det) < 1e-12) return vec2(0.0);
    vec2 dz = vec2(a.z * b.y - b.z * a.y, b.z * a.x - a.z * b.x) / det;  // NDC z per NDC x, y
    float cap = 19.0 * max(params.x, params.y) / max(params.w - params.z, 1e-6);
    return clamp(dz, vec2(-cap), vec2(cap));  // window depth (0.5 per NDC) per texel (2 NDC / res): dz itself
}

int shadow_pcf_radius(int i) {
    return int(u_shadow_override.x > 0.0 ? u_shadow_override.x : u_lights[i].shadow.w) / 2;
}

float directional_visibility(int i, vec3 P, vec3 N) {
#ifdef HAS_U_SHADOW_ATLAS
    Light li = u_lights[i];
    int v = li.views.x;
    float res = float(u_shadow_slot);
    // cascades (nearest first): the first whose slice reaches this depth
    for (int c = 0; c < li.views.y - 1 && -P.z > u_light_views[v].cascade.x; ++c) v += 1;
    vec3 L = -li.direction_radius.xyz;
    float texel = max(u_light_views[v].params.x, u_light_views[v].params.y) / res;  // world size of a texel at P
    vec4 clip = u_light_views[v].view_proj * vec4(P + shadow_offset(i, N, L, texel), 1.0);
    if (clip.w <= 0.0) return 1.0;
    vec3 ndc = clip.xyz / clip.w;
    if (any(greaterThan(abs(ndc.xy), vec2(1.0)))) return 1.0;  // outside the map: nothing casts there
    float ref = min(ndc.z * 0.5 + 0.5, 1.0);
    vec2 atlas = vec2(textureSize(u_shadow_atlas, 0));
    vec2 origin = vec2(float(v % u_shadow_columns), float(v / u_shadow_columns)) * res;
    vec2 at = origin + (ndc.xy * 0.5 + 0.5) * res;
    vec2 lo = origin + 0.5, hi = origin + res - 0.5;
    int r = shadow_pcf_radius(i);
    // each tap compares with the receiver's own plane where that tap lies (receiver-plane depth bias):
    // one reference for every tap made a tilted receiver rise above it at the kernel's edge, so a wide
    // kernel darkened open ground (PCF 9: 0.974 mean visibility on fully lit ground)
    vec2 slope = receiver_slope(mat3(u_light_views[v].view_proj), N, u_light_views[v].params) / res;
    float sum = 0.0;
    for (int y = -r; y <= r; ++y)
        for (int x = -r; x <= r; ++x)
            sum += texture(u_shadow_atlas, vec3(clamp(at + vec2(x, y), lo, hi) / atlas,
                                                min(ref + dot(slope, vec2(x, y)), 1.0)));
    return sum / float((2 * r + 1) * (2 * r + 1));
#else
    return 1.0;
#endif
}

float point_visibility(int i, vec3 P, vec3 N) {
#ifdef HAS_U_SHADOW_CUBES
    Light li = u_lights[i];
    if (li.views.w < 0) return 1.0;
    int v = li.views.x;   // its first face: every face has the same near, far and field of view
    float res = float(textureSize(u_shadow_cubes, 0).x);
    vec3 d = P - li.position_type.xyz;
    vec3 L = -d * inversesqrt(max(dot(d, d), 1e-12));
    vec3 dw = mat3(u_inv_view) * d;   // cube faces are world-axis aligned
    vec3 a = abs(dw);
    float axis = max(a.x, max(a.y, a.z));
    float texel = u_light_views[v].params.x * axis / res;   // 2 tan(45 deg) * axis / res
    vec3 b = mat3(u_inv_view) * (d + shadow_offset(i, N, L, texel));
    vec3 ab = abs(b);
    float z = max(ab.x, max(ab.y, ab.z));   // the distance along the face's axis, which the depth encodes
    float n = u_light_views[v].params.z, f = u_light_views[v].params.w;
    if (z <= n) return 1.0;
    // the kernel in the plane of the face this direction hits, one texel a step; each tap compares with
    // where its ray meets the receiver's plane (receiver-plane depth bias, exact for a perspective light)
    vec3 t1 = ab.x >= ab.y && ab.x >= ab.z ? vec3(0, 1, 0) : vec3(1, 0, 0);
    vec3 t2 = ab.z >= ab.x && ab.z >= ab.y ? vec3(0, 1, 0) : vec3(0, 0, 1);
    float step = 2.0 * z / res;
    vec3 Nw = mat3(u_inv_view) * N;
    float plane = dot(Nw, b);
    int r = shadow_pcf_radius(i);
    float cube = float(li.views.w), sum = 0.0;
    for (int y = -r; y <= r; ++y)
        for (int x = -r; x <= r; ++x) {
            vec3 dir = b + (float(x) * t1 + float(y) * t2) * step;
            float facing = dot(Nw, dir);
            float t = facing * plane > 0.0 ? clamp(plane / facing, 0.5, 2.0) : 1.0;  // along dir, to the plane
            vec3 q = abs(dir * t);
            float zq = max(max(q.x, q.y), q.z);
            float ref = min(0.5 * ((f + n) / (f - n) - 2.0 * f * n / ((f - n) * max(zq, n))) + 0.5, 1.0);
            sum += texture(u_shadow_cubes, vec4(dir, cube), ref);
        }
    return sum / float((2 * r + 1) * (2 * r + 1));
#else
    return 1.0;
#endif
}

float shadow_visibility(int i, vec3 P, vec3 N) {
    Light li = u_lights[i];
    if (li.views.z == 0 || li.views.x < 0) return 1.0;  // casts no shadow, or no map was rendered
    return li.position_type.w > 0.5 ? directional_visibility(i, P, N) : point_visibility(i, P, N);
}
#endif
