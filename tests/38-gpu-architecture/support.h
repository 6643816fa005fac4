// Lab 38-gpu-architecture: what the tests share: lab 15's pictures of lab 38's scenes (made by
// lab 15's solution, lab15/README.md), the comparison that names the first pixel that differs,
// and hand-made edge equations for the tests of 38.2 and 38.3 that must not rely on 38.1.
#pragma once
#include "cg/paths.h"
#include "cg/testing.h"
#include "render.h"
#include "scene.h"
#include "study.h"
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <vector>

namespace gputest {

using namespace gpu;

// Which triangle each pixel shows, as lab 15's rasterizer made it (tests/<lab>/lab15/*.ids).
struct Ids {
    int width = 0, height = 0;
    std::vector<int32_t> id;
};

inline Ids readIds(const std::string& path) {
    std::ifstream in(path);
    Ids ids;
    std::string word;
    if (!(in >> word >> ids.width >> ids.height) || word != "ids")
        throw std::runtime_error(path + ": missing or not an .ids file (lab15/README.md)");
    ids.id.resize(size_t(ids.width) * size_t(ids.height));
    for (int32_t& v : ids.id)
        if (!(in >> v)) throw std::runtime_error(path + ": too short");
    return ids;
}

inline std::string testsPath(const std::string& relative) {
    return cg::kitPath("tests/38-gpu-architecture/" + relative);
}
inline std::string dataScene() {
    return cg::kitPath("labs/38-gpu-architecture/data/scene.txt");
}

// The binned rasterizer's ids for a scene at one tile size.
inline std::vector<int32_t> binnedIds(const Scene& scene, int tile, QuadStats* stats = nullptr) {
    BinnedFrame f = rasterizeBinned(setupAll(scene.triangles), scene.width, scene.height, tile);
    if (stats) *stats = f.stats;
    return f.buffers.triangle;
}

// Compares ids pixel for pixel, and on a difference says where the first is, what each side
// shows, how many differ, and what that pattern most likely means.
inline ::testing::AssertionResult sameIds(const Ids& lab15, const std::vector<int32_t>& mine,
                                          const std::string& what) {
    if (mine.size() != lab15.id.size())
        return ::testing::AssertionFailure()
               << what << ": " << mine.size() << " pixels, lab 15 has " << lab15.id.size();
    long differ = 0, missing = 0, extra = 0;
    size_t first = mine.size();
    for (size_t p = 0; p < mine.size(); ++p) {
        if (mine[p] == lab15.id[p]) continue;
        if (first == mine.size()) first = p;
        ++differ;
        missing += mine[p] == -1;
        extra += lab15.id[p] == -1;
    }
    if (!differ) return ::testing::AssertionSuccess();
    const int x = int(first % size_t(lab15.width)), y = int(first / size_t(lab15.width));
    auto f = ::testing::AssertionFailure();
    f << what << ": " << differ << " of " << mine.size()
      << " pixels show another triangle than lab 15's rasterizer; the first at pixel (" << x << ", "
      << y << "): yours " << mine[first] << ", lab 15's " << lab15.id[first] << ". ";
    if (missing == differ)
        f << "Every difference is a pixel you left empty: a triangle dropped from a tile it "
             "touches (38.2, §38.8.2), or quads that stop short of the box (38.3).";
    else if (extra == differ)
        f << "Every difference is a pixel lab 15 leaves empty: pixel centres on an edge that "
             "is not top-left taken (38.1, the top-left rule of §15.6), or lanes outside the "
             "triangle or the screen written (38.3).";
    else
        f << "Check the top-left rule and the winding in 38.1 (§15.6), then the depth test "
             "(strictly nearer wins, in submission order) in 38.3.";
    return f;
}

// Edge equations by hand (in pixel units: the rasterizer only evaluates a i + b j + c), so
// that 38.2 and 38.3 are tested without 38.1.
inline TriangleSetup handSetup(std::array<EdgeEquation, 3> e, int x0, int y0, int x1, int y1,
                               float depth) {
    TriangleSetup s;
    s.edge = e;
    s.x0 = x0, s.y0 = y0, s.x1 = x1, s.y1 = y1;
    s.depth = depth;
    return s;
}
// Covers i >= 1, j >= 1, i + j <= 6: 15 pixels in the box [1, 5] x [1, 5].
inline TriangleSetup staircase(float depth = 0.5f) {
    return handSetup({EdgeEquation{1, 0, -1}, EdgeEquation{0, 1, -1}, EdgeEquation{-1, -1, 6}}, 1,
                     1, 5, 5, depth);
}
// A box with every pixel of it covered (edges that accept every pixel, so the box must be
// whole quads: x0, y0 even, x1, y1 odd, or lanes beside it would be covered too).
inline TriangleSetup fullBox(int x0, int y0, int x1, int y1, float depth) {
    EXPECT_TRUE(x0 % 2 == 0 && y0 % 2 == 0 && x1 % 2 == 1 && y1 % 2 == 1) << "test set-up";
    return handSetup({EdgeEquation{0, 0, 0}, EdgeEquation{0, 0, 0}, EdgeEquation{0, 0, 0}}, x0, y0,
                     x1, y1, depth);
}
// Only the box, for binning.
inline TriangleSetup box(int x0, int y0, int x1, int y1) {
    return handSetup({EdgeEquation{0, 0, 0}, EdgeEquation{0, 0, 0}, EdgeEquation{0, 0, 0}}, x0, y0,
                     x1, y1, 0.5f);
}

// One tile covering the whole screen.
inline Bins oneTile(int width, int height, int tileSize, std::vector<int32_t> ids) {
    Bins b;
    b.width = width, b.height = height, b.tileSize = tileSize;
    b.tilesX = (width + tileSize - 1) / tileSize, b.tilesY = (height + tileSize - 1) / tileSize;
    b.tiles.resize(size_t(b.tilesX) * size_t(b.tilesY));
    b.tiles[0] = std::move(ids);
    return b;
}

} // namespace gputest
