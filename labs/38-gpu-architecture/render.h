// The binned renderer around your functions (given; read, do not edit).
//   rasterizeBinned: set-up (38.1), binning (38.2), then every tile on its own (38.3), the
//   tiles in parallel: a tile owns its pixels, so no two threads ever write the same one.
//   renderForward / renderDeferred: the same picture, shaded during rasterization or after.
#pragma once
#include "scene.h"

#include <cg/image.h>

namespace gpu {

// What one binned rasterization did.
struct BinnedFrame {
    FrameBuffers buffers{0, 0};
    Bins bins;
    QuadStats stats;        // summed over the tiles
    int64_t binEntries = 0; // triangle indices stored in all the bins
};

std::vector<TriangleSetup> setupAll(const std::vector<ScreenTriangle>& triangles);

// The whole screen, tile by tile, on cg/parallel.h's threads (cg::ThreadLimit sets how many).
// tileSize is even, 2 or more (a quad never straddles two tiles).
BinnedFrame rasterizeBinned(const std::vector<TriangleSetup>& setups, int width, int height,
                            int tileSize);

// Shaded pictures, and how many times each called shadeSample.
struct ShadedFrame {
    cg::Image image;
    int64_t shaded = 0;
    QuadStats stats;
};
constexpr float kBackground = 0.02f; // the background's grey, linear
// Forward: every fragment that passes the depth test is shaded as it is drawn (overdraw
// shades pixels that a nearer triangle later covers). Tiles run one after another.
ShadedFrame renderForward(const Scene& scene, int tileSize);
// Deferred: the G-buffer from rasterizeBinned, then shadeDeferred (38.7).
ShadedFrame renderDeferred(const Scene& scene, int tileSize);

// Pictures: each triangle in a colour of its own (background black) with the tile grid drawn
// over it; and each tile's count of binned triangles as a grey level (white: the most).
cg::Image idPicture(const BinnedFrame& frame);
cg::Image binPicture(const BinnedFrame& frame);

// The bytes a binned rasterizer keeps: the bins' indices (4 bytes each, plus 16 per tile for
// its list) and one tile's on-chip depth and triangle buffers (8 bytes a pixel, per thread).
int64_t binnedMemoryBytes(const BinnedFrame& frame, int threads);

} // namespace gpu
