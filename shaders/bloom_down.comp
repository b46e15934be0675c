#version 430 core
// One level of the bloom pyramid from the level above it (or from the lit image): the 13-tap downsample
// of Jimenez, "Next Generation Post Processing in Call of Duty: Advanced Warfare" (SIGGRAPH 2014) — a
// centred 2x2 box and four overlapping ones around it, each tap a bilinear fetch at a texel corner. Every
// tap is a 2x2 box on the source's texel corners and the weights sum to 1, so each source texel gives a
// quarter of its light to the level below: the level keeps the light of the one above (energy in = out,
// away from the borders, where the sampler's wrap decides).
layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;
uniform sampler2D u_src;  // one level: U_SRC_MIP
layout(rgba16f) uniform writeonly image2D u_dst;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(u_dst);
    if (any(greaterThanEqual(p, size))) return;
    // a tap step of one source texel where the level halves exactly; where it does not (an odd side: 9
    // texels into 4), the pattern stretches with the ratio so it still covers the source evenly
    vec2 step = 0.5 / vec2(size);
    vec2 uv = (vec2(p) + 0.5) / vec2(size);
    float lod = float(U_SRC_MIP);
#define TAP(x, y) textureLod(u_src, uv + vec2(x, y) * step, lod).rgb
    vec3 outer = TAP(-2, 2) + TAP(2, 2) + TAP(-2, -2) + TAP(2, -2);
    vec3 edges = TAP(0, 2) + TAP(-2, 0) + TAP(2, 0) + TAP(0, -2);
    vec3 inner = TAP(-1, 1) + TAP(1, 1) + TAP(-1, -1) + TAP(1, -1);
    vec3 sum = inner * 0.125 + outer * 0.03125 + edges * 0.0625 + TAP(0, 0) * 0.125;
    imageStore(u_dst, p, vec4(min(sum, vec3(HDR_MAX)), 1.0));
}
