// Lab 38-gpu-architecture: your file. Book chapter 38, "Modern Graphics Hardware" (§38.3-38.8).
//
// Tasks, in order (handouts/38-gpu-architecture.md has the details and the pictures):
//   38.1 setupTriangle   edge equations with the top-left rule folded in, and the pixel box
//   38.2 binTriangles    sort the triangles into the screen's tiles
//   38.3 rasterizeTile   one tile in 2x2 quads: coverage, helper lanes, the depth test
//   38.4 mortonCode      Z order; texelIndex: where a texel lives in each layout
//   38.5 Cache::access   a set-associative cache with LRU replacement
//   38.6 runBranch       a branch on SIMD lanes: instructions issued, lanes kept busy
//   38.7 shadeDeferred   the lighting pass over a G-buffer
//
// Each CG_TODO throws "not implemented" until you replace it with your code.
#include "gpu.h"

#include <algorithm>
#include <cg/error.h>
#include <cg/todo.h>
#include <string>
#include <utility>

namespace gpu {

// Task 38.1 (§38.3.1, and §15.6 for the rule): w = (b - a) x (p - a) for each directed edge of
// a triangle wound so that w > 0 inside, written as a i + b j + c at pixel centres
// p = (256 i + 128, 256 j + 128); an edge that is not top-left loses 1 from c.
TriangleSetup setupTriangle(const ScreenTriangle& triangle) {
    CG_TODO("Task 38.1: three edge equations a i + b j + c (top-left rule in c) and the pixel box");
}

// Task 38.2 (§38.8.2): refuse a bad tile; clamp the pixel box to the screen, then every tile
// from the one holding
// its first pixel to the one holding its last, both included.
Bins binTriangles(const std::vector<TriangleSetup>& triangles, int width, int height,
                  int tileSize) {
    CG_TODO("Task 38.2: each triangle into every tile its clamped pixel box overlaps");
}

// Task 38.3 (§38.4, §38.8.2): quads start at even pixels, so round the clipped box's first
// pixel down to even; a quad counts when any of its four lanes is covered, and a lane outside
// the image is never covered. The edge equations step by a along a row and b down a column.
void rasterizeTile(const Bins& bins, int tile, const std::vector<TriangleSetup>& triangles,
                   FrameBuffers& buffers, QuadStats& stats, FragmentSink* sink) {
    CG_TODO("Task 38.3: the tile's triangles in 2x2 quads on even pixels: coverage, helpers, depth "
            "test");
}

// Task 38.4 (§38.7.1): spread each coordinate's bits apart, one empty bit between each pair
// (x = b15..b1 b0 becomes 0 b15 ... 0 b1 0 b0), then put y's spread bits in the gaps.
uint32_t mortonCode(uint32_t x, uint32_t y) {
    CG_TODO("Task 38.4: interleave the bits of x (even bits) and y (odd bits)");
}

// Task 38.4 (§38.7.1): the block first, then the texel inside it.
uint32_t texelIndex(Layout layout, int x, int y, int width, int height) {
    CG_TODO("Task 38.4: the texel's index in the linear, tiled and Morton layouts");
}

// Task 38.5 (§38.7.2): line = address / lineBytes; set = line mod sets; the rest of the line
// number is the tag. A hit moves its tag to the front; a miss puts it there and drops the last
// when the set holds more than `ways`.
bool Cache::access(uint64_t address) {
    CG_TODO("Task 38.5: line, set, tag; hit or miss; least recently used replacement");
}

// Task 38.6 (§38.7.3): per group, a side is issued when any lane takes it; the issue slots are
// the group's full width for every instruction issued.
DivergenceStats runBranch(const std::vector<bool>& takes, int width, int thenCost, int elseCost) {
    CG_TODO("Task 38.6: per group of lanes, the sides issued and the lanes busy");
}

// Task 38.7 (§38.8.1): one shadeSample per covered pixel, from that pixel's own G-buffer entry.
std::vector<glm::vec3> shadeDeferred(const GBuffer& gbuffer, const std::vector<Light>& lights,
                                     const glm::vec3& background, int64_t& shaded) {
    CG_TODO("Task 38.7: shade each covered pixel once from its G-buffer entry");
}

} // namespace gpu
