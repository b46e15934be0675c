#ifndef RGRAPH_SHADOWS_GLSL
#define RGRAPH_SHADOWS_GLSL
// Shadow-map visibility of light i at a view-space point, for the compositions. The scene's shadow maps
// share one depth atlas (pipelines/fragments/shadows.yaml): shadow view v is slot
// (v % u_shadow_columns, v / u_shadow_columns), u_shadow_slot texels a side, and its matrix is
// u_light_views[v] (a directional light's one view; a point light's six cube faces, picked here by the
// direction from the light). The lookup point is pushed off the surface by the scene's per-light
// settings (u_lights[i].shadow: bias along the light and normal bias, both in shadow-map texels at that
// point, so they hold at any resolution and distance) and filtered over pcf x pcf comparisons, each
// bilinear (hardware PCF), clamped inside the slot so no neighbour's map bleeds in.
#include "lib/frame.glsl"

#include "lib/shadow_params.glsl"
uniform sampler2DShadow u_shadow_atlas;

int cube_face(vec3 d) {
    vec3 a = abs(d);
    if (a.x >= a.y && a.x >= a.z) return d.x > 0.0 ? 0 : 1;
    if (a.y >= a.z) return d.y > 0.0 ? 2 : 3;
    return d.z > 0.0 ? 4 : 5;
}

float shadow_visibility(int i, vec3 P, vec3 N) {
    Light li = u_lights[i];
    if (li.views.z == 0 || li.views.x < 0) return 1.0;  // casts no shadow, or no map was rendered
    int v = li.views.x;
    float res = float(u_shadow_slot);
    vec3 L;
    float texel;   // world size of one shadow-map texel at P
    if (li.position_type.w > 0.5) {
        // cascades (nearest first): the first whose slice reaches this depth
        for (int c = 0; c < li.views.y - 1 && -P.z > u_light_views[v].cascade.x; ++c) v += 1;
        L = -li.direction_radius.xyz;
        texel = max(u_light_views[v].params.x, u_light_views[v].params.y) / res;
    } else {
        vec3 d = P - li.position_type.xyz;
        vec3 dw = mat3(u_inv_view) * d;   // cube faces are world-axis aligned
        v += cube_face(dw);
        float axis = max(abs(dw.x), max(abs(dw.y), abs(dw.z)));
        L = -d * inversesqrt(max(dot(d, d), 1e-12));
        texel = u_light_views[v].params.x * axis / res;
    }
    float cos_t = clamp(dot(N, L), 0.0, 1.0);
    float sin_t = sqrt(max(1.0 - cos_t * cos_t, 0.0));
    float bias = u_shadow_override.y >= 0.0 ? u_shadow_override.y : li.shadow.y;
    float normal_bias = u_shadow_override.z >= 0.0 ? u_shadow_override.z : li.shadow.z;
    vec3 Pb = P + N * (normal_bias * texel * sin_t) + L * (bias * texel);
    vec4 clip = u_light_views[v].view_proj * vec4(Pb, 1.0);
    if (clip.w <= 0.0) return 1.0;
    vec3 ndc = clip.xyz / clip.w;
    if (any(greaterThan(abs(ndc.xy), vec2(1.0)))) return 1.0;  // outside the map: nothing casts there
    float ref = min(ndc.z * 0.5 + 0.5, 1.0);
    vec2 atlas = vec2(textureSize(u_shadow_atlas, 0));
    vec2 origin = vec2(float(v % u_shadow_columns), float(v / u_shadow_columns)) * res;
    vec2 at = origin + (ndc.xy * 0.5 + 0.5) * res;
    vec2 lo = origin + 0.5, hi = origin + res - 0.5;
    int r = int(u_shadow_override.x > 0.0 ? u_shadow_override.x : li.shadow.w) / 2;
    float sum = 0.0;
    for (int y = -r; y <= r; ++y)
        for (int x = -r; x <= r; ++x)
            sum += texture(u_shadow_atlas, vec3(clamp(at + vec2(x, y), lo, hi) / atlas, ref));
    return sum / float((2 * r + 1) * (2 * r + 1));
}
#endif
