// Two-band spherical harmonics for per-pixel directional visibility (view space), stored as
// (mean visibility, c1y, c1z, c1x): band 0 is kept as the plain mean so the AOV reads as AO.
#ifndef RGRAPH_SH_GLSL
#define RGRAPH_SH_GLSL
const float SH_Y00 = 0.282094792;   // 1 / (2 sqrt(pi))
const float SH_Y1 = 0.488602512;    // sqrt(3 / (4 pi))
const float SH_TWO_PI = 6.28318530718;

// Visibility along w, normalised by what the same two bands give for an unoccluded hemisphere
// around N (0.5 + 0.75 n.w), so open surfaces get exactly 1 and fully enclosed ones 0.
float sh_visibility(vec4 vis, vec3 N, vec3 w) {
    float v = vis.x * 0.5 + SH_Y1 * dot(vis.yzw, w.yzx);
    float open = 0.5 + 0.75 * dot(N, w);
    return clamp(v / max(open, 1e-3), 0.0, 1.0);
}
#endif
