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
    const int64_t area =
        (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[1].y - v[0].y) * (v[2].x - v[0].x);
    if (area == 0) { // covers nothing: an empty box and edges that reject every pixel
        s.x0 = 0, s.x1 = -1, s.y0 = 0, s.y1 = -1;
        for (EdgeEquation& e : s.edge)
            e = {0, 0, -1};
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
    const int64_t xMin = std::min({v[0].x, v[1].x, v[2].x}),
                  xMax = std::max({v[0].x, v[1].x, v[2].x});
    const int64_t yMin = std::min({v[0].y, v[1].y, v[2].y}),
                  yMax = std::max({v[0].y, v[1].y, v[2].y});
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
    for (size_t index = 0; index < triangles.size(); ++index) {
        const TriangleSetup& s = triangles[index];
        const int x0 = std::max(s.x0, 0), x1 = std::min(s.x1, width - 1);
        const int y0 = std::max(s.y0, 0), y1 = std::min(s.y1, height - 1);
        if (x0 > x1 || y0 > y1) continue; // off screen, or no pixel centre at all
        for (int ty = y0 / tileSize; ty <= y1 / tileSize; ++ty)
            for (int tx = x0 / tileSize; tx <= x1 / tileSize; ++tx)
                bins.tiles[size_t(ty) * size_t(bins.tilesX) + size_t(tx)].push_back(int32_t(index));
    }
    return bins;
}

// Task 38.3 (§38.4, §38.8.2): quads start at even pixels, so round the clipped box's first
// pixel down to even; a quad counts when any of its four lanes is covered, and a lane outside
// the image is never covered. The edge equations step by a along a row and b down a column.
void rasterizeTile(const Bins& bins, int tile, const std::vector<TriangleSetup>& triangles,
                   FrameBuffers& buffers, QuadStats& stats, FragmentSink* sink) {
    // For speed, the quads of a row pair are counted, not visited one by one: a triangle is
    // convex, so the centres it covers in one pixel row form one span [l, r], where each edge's
    // a i + (b j + c) >= 0 bounds i from one side; a row's span touches the quads (l - qx0) / 2
    // to (r - qx0) / 2, and a quad counts once when both rows of it touch it.
    const int size = bins.tileSize;
    const int tx0 = (tile % bins.tilesX) * size, ty0 = (tile / bins.tilesX) * size;
    const int tx1 = std::min(tx0 + size, bins.width) - 1,
              ty1 = std::min(ty0 + size, bins.height) - 1;
    const int width = buffers.width;
    float* depth = buffers.depth.data();
    int32_t* ids = buffers.triangle.data();
    for (const int32_t id : bins.tiles[size_t(tile)]) {
        const TriangleSetup& s = triangles[size_t(id)];
        const int x0 = std::max(s.x0, tx0), x1 = std::min(s.x1, tx1);
        const int y0 = std::max(s.y0, ty0), y1 = std::min(s.y1, ty1);
        if (x0 > x1 || y0 > y1) continue;
        const int qx0 = x0 & ~1, qy0 = y0 & ~1; // the quads' grid is the screen's, not the box's
        // The covered span of row j inside [x0, x1], empty when l > r. Each bound is first
        // guessed in floating point, then corrected by the exact integer test (a division per
        // edge per row costs more than the row's depth tests).
        double inv[3];
        for (int k = 0; k < 3; ++k)
            inv[k] = s.edge[size_t(k)].a ? 1.0 / double(s.edge[size_t(k)].a) : 0.0;
        auto span = [&](int j, int64_t& l, int64_t& r) {
            l = x0, r = x1;
            if (j < y0 || j > y1) {
                l = 1, r = 0;
                return;
            } // outside the box: nothing covered
            for (int k = 0; k < 3; ++k) {
                const EdgeEquation& e = s.edge[size_t(k)];
                const int64_t rest = e.b * j + e.c; // covered where a i + rest >= 0
                if (e.a == 0) {
                    if (rest < 0) l = 1, r = 0; // parallel to the row: all or none
                    continue;
                }
                int64_t i = int64_t(-double(rest) * inv[k]); // near the crossing (truncated)
                if (e.a > 0) { // i >= the crossing: the smallest i with a i + rest >= 0
                    while (e.a * i + rest < 0)
                        ++i;
                    while (e.a * (i - 1) + rest >= 0)
                        --i;
                    l = std::max(l, i);
                } else { // i <= the crossing: the largest such i
                    while (e.a * i + rest < 0)
                        --i;
                    while (e.a * (i + 1) + rest >= 0)
                        ++i;
                    r = std::min(r, i);
                }
            }
        };
        const float z = s.depth;
        for (int qy = qy0; qy <= y1; qy += 2) {
            int64_t l[2], r[2];
            span(qy, l[0], r[0]);
            span(qy + 1, l[1], r[1]);
            // Quads touched by each row, as quad numbers (x - qx0) / 2; then their union.
            int64_t quads = 0, n = 0;
            int64_t ql[2], qr[2];
            for (int k = 0; k < 2; ++k) {
                if (l[k] > r[k]) {
                    ql[k] = 1, qr[k] = 0;
                    continue;
                }
                ql[k] = (l[k] - qx0) >> 1, qr[k] = (r[k] - qx0) >> 1;
                quads += qr[k] - ql[k] + 1;
                n += r[k] - l[k] + 1;
            }
            quads -= std::max<int64_t>(0, std::min(qr[0], qr[1]) - std::max(ql[0], ql[1]) + 1);
            if (!n) continue;
            stats.quads += quads, stats.covered += n, stats.helpers += 4 * quads - n;
            // The depth test, lane by lane along each row's span (without a sink, written
            // without branches: with depths in random order, a branch on "nearer" is
            // mispredicted half the time).
            for (int k = 0; k < 2; ++k) {
                float* d = depth + size_t(qy + k) * size_t(width);
                int32_t* t = ids + size_t(qy + k) * size_t(width);
                int64_t passed = 0;
                if (!sink) {
                    for (int64_t x = l[k]; x <= r[k]; ++x) {
                        const int32_t nearer = -int32_t(z < d[x]); // all ones when nearer
                        passed -= nearer;
                        d[x] = std::min(z, d[x]); // no branch to mispredict
                        t[x] ^= (t[x] ^ id) & nearer;
                    }
                } else {
                    for (int64_t x = l[k]; x <= r[k]; ++x)
                        if (z < d[x]) {
                            d[x] = z, t[x] = id, ++passed;
                            sink->fragment(int(x), qy + k, id);
                        }
                }
                stats.depthPassed += passed;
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
    case Layout::Linear:
        return uint32_t(y) * uint32_t(width) + uint32_t(x);
    case Layout::Tiled: {
        const uint32_t blocksX = uint32_t(width / kBlockTexels);
        const uint32_t block = uint32_t(y / kBlockTexels) * blocksX + uint32_t(x / kBlockTexels);
        return block * kBlockTexels * kBlockTexels + uint32_t(y % kBlockTexels) * kBlockTexels +
               uint32_t(x % kBlockTexels);
    }
    case Layout::Morton:
        return mortonCode(uint32_t(x), uint32_t(y));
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
        for (size_t i = g; i < end; ++i)
            (takes[i] ? nThen : nElse) += 1;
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
