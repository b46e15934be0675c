#ifndef RGRAPH_VIS_BINS_GLSL
#define RGRAPH_VIS_BINS_GLSL
// Triangles too large for one invocation, one entry per (triangle, VIS_TILE x VIS_TILE tile) of their
// bounds: x the triangle, y the tile (x | y << 16); VIS_EMPTY where an allocation did not fit. The count
// starts at zero (a zeroed buffer) and the compute resolve sets it back to zero for the next frame.
layout(std430) buffer VisBins {
    uint vis_bin_count;
    uint vis_bin_pad0, vis_bin_pad1, vis_bin_pad2;
    uvec2 vis_bins[];
};
#endif
