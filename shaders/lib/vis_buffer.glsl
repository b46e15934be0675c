// The visibility buffer and the tile bins of pipelines/visibility.yaml (pass storage blocks).
// VIS_INT64 (set by the rasteriser from VIS_ATOMICS and the system define RGRAPH_ATOMIC_INT64) views
// each pixel as one uint64 key (depth bits << 32 | triangle id); otherwise as two uint words, the id
// at 2i and the depth bits at 2i + 1 -- the same bytes on a little-endian device.
#if defined(VIS_INT64) && VIS_INT64
layout(std430) buffer VisBuffer { uint64_t vis_keys[]; };
#else
layout(std430) buffer VisBuffer { uint vis_words[]; };
#endif

// Triangles too large for one invocation, one entry per (triangle, VIS_TILE x VIS_TILE tile) of their
// bounds: x the triangle, y the tile (x | y << 16); VIS_EMPTY where an allocation did not fit.
layout(std430) buffer VisBins {
    uint vis_bin_count;
    uint vis_bin_pad0, vis_bin_pad1, vis_bin_pad2;
    uvec2 vis_bins[];
};
