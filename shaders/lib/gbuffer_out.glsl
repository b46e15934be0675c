// G-buffer outputs shared by every material's G-buffer pass (see pipelines/deferred.yaml). A target
// nothing reads is dropped: its location's draw buffer is GL_NONE and these writes go nowhere.
layout(location = 0) out vec4 o_normal;     // view-space unit normal, w = roughness
layout(location = 1) out vec4 o_albedo;     // albedo, a = metallic
layout(location = 2) out uint o_material;   // material id (1 lambert, 2 pbr; the background is in the depth)
layout(location = 3) out float o_reflectivity;  // SSR weight (dropped without SSR)
layout(location = 4) out vec4 o_emissive;   // emissive rgb, a = material occlusion (dropped when the
                                            // scene has neither emission nor textures)
layout(location = 5) out vec4 o_position;   // only with gbuffer.position_format != depth: linear depth
                                            // alone, or view-space position + depth
layout(location = 6) out vec2 o_velocity;   // screen motion since last frame (dropped unless a pass reads it)
#include "lib/velocity.glsl"

// The position target: the linear depth alone in a one-channel target (OUT5_COMPONENTS == 1),
// (P.xyz, depth) in a four-channel one.
vec4 gbuffer_position_value(vec3 view_pos) {
#if OUT5_COMPONENTS == 1
    return vec4(-view_pos.z);
#else
    return vec4(view_pos, -view_pos.z);
#endif
}

// A unit normal that faces the viewer: back faces (and degenerate normals) are fixed here,
// before they reach the G-buffer, so lighting never sees n.v < 0 from a flipped normal.
// A zero (or NaN) vertex normal — a mesh without one there — falls back to the geometric normal
// of the triangle, which faces the viewer by construction (screen-space derivatives) and is not flipped.
vec3 facing_normal(vec3 n, vec3 view_pos) {
    float len2 = dot(n, n);
    if (!(len2 > 1e-12)) {
        n = normalize(cross(dFdx(view_pos), dFdy(view_pos)));
    } else {
        n *= inversesqrt(len2);
        if (!gl_FrontFacing) n = -n;
    }
    if (any(isnan(n))) n = vec3(0.0, 0.0, 1.0);
    return n;
}
