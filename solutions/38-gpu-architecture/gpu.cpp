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
    std::array<FixedPoint, 3> v = triangle.v;
    TriangleSetup s{};
    s.depth = triangle.depth;
    const int64_t area = (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[1].y - v[0].y) * (v[2].x - v[0].x);
    if (area == 0) { // covers nothing: an empty box and edges that reject every pixel
        s.x0 = 0, s.x1 = -1, s.y0 = 0, s.y1 = -1;
        for (EdgeEquation& e : s.edge) e = {0, 0, -1};
        return s;
    }
    if (area < 0) std::swap(v[1], v[2]); // w > 0 inside
    const int64_t half = kSubpixelOne / 2;
    for (int k = 0; k < 3; ++k) {
        const FixedPoint a = v[size_t((k + 1) % 3)], b = v[size_t((k + 2) % 3)];
        const int64_t dx = b.x - a.x, dy = b.y - a.y;
        const bool topLeft = (dy == 0 && dx > 0) || dy < 0; // y down: top runs right, left up
        s.edge[size_t(k)] = {-dy * kSubpixelOne, dx * kSubpixelOne,
                             dx * (half - a.y) - dy * (half - a.x) - (topLeft ? 0 : 1)};
    }
    const int64_t xMin = std::min({v[0].x, v[1].x, v[2].x}), xMax = std::max({v[0].x, v[1].x, v[2].x});
    const int64_t yMin = std::min({v[0].y, v[1].y, v[2].y}), yMax = std::max({v[0].y, v[1].y, v[2].y});
    // The first centre at or right of xMin: 256 i + 128 >= xMin; the last at or left of xMax.
    s.x0 = int((xMin - half + kSubpixelOne - 1) >> kSubpixelBits);
    s.x1 = int((xMax - half) >> kSubpixelBits);
    s.y0 = int((yMin - half + kSubpixelOne - 1) >> kSubpixelBits);
    s.y1 = int((yMax - half) >> kSubpixelBits);
    return s;
}

// Task 38.2 (§38.8.2): refuse a bad tile; clamp the pixel box to the screen, then every tile
// from the one holding
// its first pixel to the one holding its last, both included.
Bins binTriangles(const std::vector<TriangleSetup>& triangles, int width, int height,
                  int tileSize) {
    if (tileSize < 2 || tileSize % 2 != 0)
        throw cg::InputError("a tile of " + std::to_string(tileSize) +
                             " pixels: the tile side must be even and at least 2");
    Bins bins;
    bins.width = width, bins.height = height, bins.tileSize = tileSize;
    bins.tilesX = (width + tileSize - 1) / tileSize;
    bins.tilesY = (height + tileSize - 1) / tileSize;
    bins.tiles.resize(size_t(bins.tilesX) * size_t(bins.tilesY));
    for (size_t i = 0; i < triangles.size(); ++i) {
        const TriangleSetup& s = triangles[i];
        const int x0 = std::max(s.x0, 0), x1 = std::min(s.x1, width - 1);
        const int y0 = std::max(s.y0, 0), y1 = std::min(s.y1, height - 1);
        if (x0 > x1 || y0 > y1) continue; // off screen, or no pixel centre at all
        for (int ty = y0 / tileSize; ty <= y1 / tileSize; ++ty)
            for (int tx = x0 / tileSize; tx <= x1 / tileSize; ++tx)
                bins.tiles[size_t(ty) * size_t(bins.tilesX) + size_t(tx)].push_back(int32_t(i));
    }
    return bins;
}

// Task 38.3 (§38.4, §38.8.2): quads start at even pixels, so round the clipped box's first
// pixel down to even; a quad counts when any of its four lanes is covered, and a lane outside
// the image is never covered. The edge equations step by a along a row and b down a column.
void rasterizeTile(const Bins& bins, int tile, const std::vector<TriangleSetup>& triangles,
                   FrameBuffers& buffers, QuadStats& stats, FragmentSink* sink) {
    const int size = bins.tileSize;
    const int tx0 = (tile % bins.tilesX) * size, ty0 = (tile / bins.tilesX) * size;
    const int tx1 = std::min(tx0 + size, bins.width) - 1, ty1 = std::min(ty0 + size, bins.height) - 1;
    const int width = buffers.width, height = buffers.height;
    for (const int32_t id : bins.tiles[size_t(tile)]) {
        const TriangleSetup& s = triangles[size_t(id)];
        const int x0 = std::max(s.x0, tx0), x1 = std::min(s.x1, tx1);
        const int y0 = std::max(s.y0, ty0), y1 = std::min(s.y1, ty1);
        if (x0 > x1 || y0 > y1) continue;
        const int qx0 = x0 & ~1, qy0 = y0 & ~1; // the quads' grid is the screen's, not the box's
        const EdgeEquation &e0 = s.edge[0], &e1 = s.edge[1], &e2 = s.edge[2];
        for (int qy = qy0; qy <= y1; qy += 2) {
            int64_t w0 = e0.at(qx0, qy), w1 = e1.at(qx0, qy), w2 = e2.at(qx0, qy);
            for (int qx = qx0; qx <= x1; qx += 2) {
                // Lanes 0..3: (qx, qy), (qx + 1, qy), (qx, qy + 1), (qx + 1, qy + 1).
                const int64_t l0[4] = {w0, w0 + e0.a, w0 + e0.b, w0 + e0.a + e0.b};
                const int64_t l1[4] = {w1, w1 + e1.a, w1 + e1.b, w1 + e1.a + e1.b};
                const int64_t l2[4] = {w2, w2 + e2.a, w2 + e2.b, w2 + e2.a + e2.b};
                unsigned mask = 0;
                for (int lane = 0; lane < 4; ++lane)
                    if ((l0[lane] | l1[lane] | l2[lane]) >= 0) mask |= 1u << lane;
                if (qx + 1 >= width) mask &= ~0b1010u; // right column outside the image
                if (qy + 1 >= height) mask &= ~0b1100u; // bottom row outside the image
                w0 += 2 * e0.a, w1 += 2 * e1.a, w2 += 2 * e2.a;
                if (!mask) continue;
                const int n = __builtin_popcount(mask);
                stats.quads += 1, stats.covered += n, stats.helpers += 4 - n;
                for (int lane = 0; lane < 4; ++lane) {
                    if (!(mask & (1u << lane))) continue;
                    const int x = qx + (lane & 1), y = qy + (lane >> 1);
                    const size_t p = size_t(y) * size_t(width) + size_t(x);
                    if (s.depth < buffers.depth[p]) {
                        buffers.depth[p] = s.depth;
                        buffers.triangle[p] = id;
                        stats.depthPassed += 1;
                        if (sink) sink->fragment(x, y, id);
                    }
                }
            }
        }
    }
}

// Task 38.4 (§38.7.1): spread each coordinate's bits apart, one empty bit between each pair
// (x = b15..b1 b0 becomes 0 b15 ... 0 b1 0 b0), then put y's spread bits in the gaps.
uint32_t mortonCode(uint32_t x, uint32_t y) {
    auto spread = [](uint32_t v) {
        v &= 0x0000ffffu;
        v = (v | (v << 8)) & 0x00ff00ffu;
        v = (v | (v << 4)) & 0x0f0f0f0fu;
        v = (v | (v << 2)) & 0x33333333u;
        v = (v | (v << 1)) & 0x55555555u;
        return v;
    };
    return spread(x) | (spread(y) << 1);
}

// Task 38.4 (§38.7.1): the block first, then the texel inside it.
uint32_t texelIndex(Layout layout, int x, int y, int width, int height) {
    (void)height;
    switch (layout) {
    case Layout::Linear: return uint32_t(y) * uint32_t(width) + uint32_t(x);
    case Layout::Tiled: {
        const uint32_t blocksX = uint32_t(width / kBlockTexels);
        const uint32_t block = uint32_t(y / kBlockTexels) * blocksX + uint32_t(x / kBlockTexels);
        return block * kBlockTexels * kBlockTexels + uint32_t(y % kBlockTexels) * kBlockTexels +
               uint32_t(x % kBlockTexels);
    }
    case Layout::Morton: return mortonCode(uint32_t(x), uint32_t(y));
    }
    return 0;
}

// Task 38.5 (§38.7.2): line = address / lineBytes; set = line mod sets; the rest of the line
// number is the tag. A hit moves its tag to the front; a miss puts it there and drops the last
// when the set holds more than `ways`.
bool Cache::access(uint64_t address) {
    const uint64_t line = address / uint64_t(config_.lineBytes);
    const uint64_t set = line % uint64_t(sets_), tag = line / uint64_t(sets_);
    std::vector<uint64_t>& held = tags_[size_t(set)];
    const auto it = std::find(held.begin(), held.end(), tag);
    if (it != held.end()) {
        std::rotate(held.begin(), it, it + 1); // most recently used first
        ++hits_;
        return true;
    }
    held.insert(held.begin(), tag);
    if (held.size() > size_t(config_.ways)) held.pop_back(); // the least recently used goes
    ++misses_;
    return false;
}

// Task 38.6 (§38.7.3): per group, a side is issued when any lane takes it; the issue slots are
// the group's full width for every instruction issued.
DivergenceStats runBranch(const std::vector<bool>& takes, int width, int thenCost, int elseCost) {
    DivergenceStats d;
    for (size_t g = 0; g < takes.size(); g += size_t(width)) {
        const size_t end = std::min(takes.size(), g + size_t(width));
        int64_t nThen = 0, nElse = 0;
        for (size_t i = g; i < end; ++i) (takes[i] ? nThen : nElse) += 1;
        const int64_t issued = (nThen ? thenCost : 0) + (nElse ? elseCost : 0);
        d.issued += issued;
        d.active += nThen * thenCost + nElse * elseCost;
        d.slots += int64_t(width) * issued;
    }
    return d;
}

// Task 38.7 (§38.8.1): one shadeSample per covered pixel, from that pixel's own G-buffer entry.
std::vector<glm::vec3> shadeDeferred(const GBuffer& gbuffer, const std::vector<Light>& lights,
                                     const glm::vec3& background, int64_t& shaded) {
    std::vector<glm::vec3> image(size_t(gbuffer.width) * size_t(gbuffer.height), background);
    shaded = 0;
    for (int y = 0; y < gbuffer.height; ++y)
        for (int x = 0; x < gbuffer.width; ++x) {
            const size_t p = size_t(y) * size_t(gbuffer.width) + size_t(x);
            if (gbuffer.triangle[p] < 0) continue;
            image[p] = shadeSample(gbuffer.albedo[p], x, y, gbuffer.depth[p], lights);
            ++shaded;
        }
    return image;
}

} // namespace gpu
