// The visibility buffer and the tile bins of pipelines/visibility.yaml (pass storage blocks).
// VIS_INT64 (set by the rasteriser from VIS_ATOMICS and the system define RGRAPH_ATOMIC_INT64) views
// each pixel as one uint64 key (depth bits << 32 | triangle id); otherwise as two uint words, the id
// at 2i and the depth bits at 2i + 1 -- the same bytes on a little-endian device. Both are stored
// inverted (~key, kept with atomicMax: the nearest surface, the lower id on a tie) so that zero is an
// empty pixel: the buffer starts zeroed (a `carried` buffer) and the compute resolve leaves each pixel
// zero again after reading it, which spares the frame a clear pass.
#if defined(VIS_INT64) && VIS_INT64
layout(std430) buffer VisBuffer { uint64_t vis_keys[]; };
#else
layout(std430) buffer VisBuffer { uint vis_words[]; };
#endif

#include "lib/vis_bins.glsl"
