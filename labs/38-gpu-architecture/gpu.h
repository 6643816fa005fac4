// Lab 38: a GPU's organization, in software (Chapter 38).
//   A binned rasterizer: triangles sorted into screen tiles first, each tile then rasterized
//   alone, in 2x2 quads, with the helper lanes a quad carries counted (§38.8.2, §38.4).
//   Texture memory: where a texel lives in a linear, a tiled and a Morton layout, and a
//   set-associative cache that says how often a fetch finds its line (§38.6, §38.7.1-38.7.2).
//   SIMD divergence: the lanes a branchy shader keeps busy (§38.7.3).
//   Deferred shading: visibility first into a G-buffer, lighting once per pixel (§38.8.1).
// Tasks 38.1-38.7 are in gpu.cpp; scene.h reads the triangles, render.h drives the tasks.
#pragma once
#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <limits>
#include <vector>

namespace gpu {

// ---- Triangles on the screen ------------------------------------------------------------

// Screen positions in fixed point, 1/256 of a pixel, as lab 15's rasterizer has them (§15.6):
// (0, 0) is the image's top-left corner, y grows downwards, pixel (i, j) has its centre at
// (i + 1/2, j + 1/2).
constexpr int kSubpixelBits = 8;
constexpr int64_t kSubpixelOne = int64_t(1) << kSubpixelBits;
struct FixedPoint {
    int64_t x, y;
};

// One triangle of the scene, already on the screen. The whole triangle lies at one depth (the
// lab is about where the work goes, not about interpolation): nearer is smaller.
struct ScreenTriangle {
    std::array<FixedPoint, 3> v; // corners, either winding
    float depth;                 // one depth for the whole triangle
    glm::vec3 albedo;            // its colour, for shading
};

// An edge function in the form the rasterizer steps: w(i, j) = a i + b j + c at the centre of
// pixel (i, j), in units of (1/256 pixel)^2, with the top-left rule already folded into c, so
// that pixel (i, j) is covered exactly when w(i, j) >= 0 for all three edges.
struct EdgeEquation {
    int64_t a, b, c;
    int64_t at(int i, int j) const { return a * i + b * j + c; }
};

// A triangle ready to rasterize: its three edge equations and the pixels whose centres may be
// inside, [x0, x1] x [y0, y1] (inclusive), not yet clamped to any image. A triangle that covers
// no pixel centre at all (zero area) has x0 > x1.
struct TriangleSetup {
    std::array<EdgeEquation, 3> edge;
    int x0, y0, x1, y1; // pixel indices, inclusive
    float depth;
    bool covers(int i, int j) const {
        return edge[0].at(i, j) >= 0 && edge[1].at(i, j) >= 0 && edge[2].at(i, j) >= 0;
    }
};

// Task 38.1: triangle set-up (§38.3.1; the edge functions and the top-left rule of §15.6):
// either winding; an edge that is neither a top nor a left edge gets c one less, so that a
// centre exactly on it is outside. A triangle of zero area gets x0 > x1.
TriangleSetup setupTriangle(const ScreenTriangle& triangle);

// ---- Binning (§38.8.2) ------------------------------------------------------------------

// The screen cut into square tiles of tileSize pixels (the last row and column may be
// narrower), and for each tile, in row-major order, the triangles that may touch it, in the
// order they were submitted (so that equal depths resolve as a one-pass rasterizer does).
struct Bins {
    int width = 0, height = 0, tileSize = 0;
    int tilesX = 0, tilesY = 0;
    std::vector<std::vector<int32_t>> tiles; // tilesX * tilesY lists of triangle indices
};

// Task 38.2: sort every triangle into each tile its pixel box [x0, x1] x [y0, y1] overlaps,
// inside the width x height screen. A triangle wholly off screen or of zero area goes nowhere.
// A tileSize that is not even and at least 2 is refused with cg::InputError (a quad would
// straddle two tiles, or the tiles would never end).
Bins binTriangles(const std::vector<TriangleSetup>& triangles, int width, int height, int tileSize);

// ---- Rasterizing a tile in 2x2 quads (§38.4, §38.8.2) ------------------------------------

// The rasterizer's output: per pixel, the depth and which triangle covers it.
struct FrameBuffers {
    int width = 0, height = 0;
    std::vector<float> depth;      // the nearest fragment's depth so far; starts at +infinity
    std::vector<int32_t> triangle; // that fragment's triangle index; -1: none
    FrameBuffers(int w, int h) : width(w), height(h) { clear(); }
    void clear() {
        depth.assign(size_t(width) * size_t(height), std::numeric_limits<float>::infinity());
        triangle.assign(size_t(width) * size_t(height), -1);
    }
};

// What the quads cost. A quad is the 2x2 block of pixels (2m, 2n) to (2m+1, 2n+1): a GPU
// shades pixels four at a time so that it can take differences between neighbours (texture
// derivatives, §38.6.1). A quad is launched when a triangle covers at least one of its pixel
// centres; its lanes whose centres the triangle does not cover (outside the triangle, or
// outside the image) still run, as helper lanes, and their results are thrown away.
struct QuadStats {
    int64_t quads = 0;       // quads launched
    int64_t covered = 0;     // lanes whose pixel the triangle covers
    int64_t helpers = 0;     // the other lanes of launched quads: 4 * quads - covered
    int64_t depthPassed = 0; // covered lanes that were nearer than the depth buffer (written)
    QuadStats& operator+=(const QuadStats& o) {
        quads += o.quads, covered += o.covered, helpers += o.helpers, depthPassed += o.depthPassed;
        return *this;
    }
};

// Called for each fragment that passes the depth test, in order (forward shading's hook).
struct FragmentSink {
    virtual ~FragmentSink() = default;
    virtual void fragment(int x, int y, int32_t triangle) = 0;
};

// Task 38.3: rasterize tile `tile` (an index into bins.tiles) of the screen: for each of the
// tile's triangles in order, for each quad of even-aligned pixels inside the tile and the
// triangle's pixel box, the quad's coverage; count it in `stats`, and depth-test each covered
// pixel (strictly nearer wins), writing depth and triangle and calling sink (if given).
void rasterizeTile(const Bins& bins, int tile, const std::vector<TriangleSetup>& triangles,
                   FrameBuffers& buffers, QuadStats& stats, FragmentSink* sink = nullptr);

// ---- Texture memory (§38.6-38.7) --------------------------------------------------------

// Where texel (x, y) of a width x height texture lives, counted in texels from the start.
enum class Layout {
    Linear, // row after row: y * width + x
    Tiled,  // square blocks of kBlockTexels x kBlockTexels texels, blocks row after row, the
            // texels of a block row after row
    Morton, // the bits of x and y interleaved (Z order): x's bit k goes to bit 2k, y's to 2k+1
};
constexpr int kBlockTexels = 4; // the tiled layout's block side: 16 texels, 64 bytes at 4 each

// Task 38.4: the Morton (Z-order) code of (x, y), each below 2^16: bit k of x at bit 2k of the
// result, bit k of y at bit 2k + 1.
uint32_t mortonCode(uint32_t x, uint32_t y);

// Task 38.4: the texel's index in the layout. Tiled needs width and height multiples of
// kBlockTexels, Morton a square power-of-two texture (the tests use no other).
uint32_t texelIndex(Layout layout, int x, int y, int width, int height);

// A set-associative cache with least-recently-used replacement (§38.7.2): `lines` lines of
// `lineBytes` bytes each, in sets of `ways` lines; a byte address belongs to memory line
// address / lineBytes, which may be kept only in set (line mod sets).
struct CacheConfig {
    int lineBytes = 64; // bytes per line, a power of two
    int lines = 64;     // lines in all (capacity lineBytes * lines)
    int ways = 4;       // lines per set; lines / ways sets; ways == lines: fully associative
};

class Cache {
public:
    explicit Cache(const CacheConfig& config)
        : config_(config), sets_(config.lines / config.ways), tags_(size_t(sets_)) {}
    // Task 38.5: look the byte address up: true on a hit. On a miss its line is brought in,
    // replacing the set's least recently used line when the set is full. Either way the line
    // becomes the set's most recently used.
    bool access(uint64_t address);
    int64_t hits() const { return hits_; }
    int64_t misses() const { return misses_; }
    double hitRate() const { return hits_ + misses_ ? double(hits_) / double(hits_ + misses_) : 0; }

private:
    CacheConfig config_;
    int sets_;
    // Per set, the tags it holds, most recently used first (at most config_.ways of them).
    std::vector<std::vector<uint64_t>> tags_;
    int64_t hits_ = 0, misses_ = 0;
};

// ---- SIMD divergence (§38.7.3) ----------------------------------------------------------

// A shader `if (condition) { thenCost instructions } else { elseCost instructions }` run on
// groups of `width` lanes in lock step: a group issues a side's instructions when any of its
// lanes takes that side; the lanes that do not take it sit idle.
struct DivergenceStats {
    int64_t issued = 0; // instructions issued, summed over the groups
    int64_t active = 0; // lane-instructions that did useful work (a lane on its own side)
    int64_t slots = 0;  // lane-instructions issued: width * issued
    double activeFraction() const { return slots ? double(active) / double(slots) : 0.0; }
};

// Task 38.6: run the branch over `takes` (one entry per lane; lanes
// 0..width-1 are the first group, and so on; a last group that is short has its missing lanes
// idle through whatever it issues).
DivergenceStats runBranch(const std::vector<bool>& takes, int width, int thenCost, int elseCost);

// ---- Deferred shading (§38.8.1) ---------------------------------------------------------

// A point light above the screen: position in pixels (x, y) and height above the image plane
// z > 0, in pixels; its colour is an intensity that falls off with the squared distance.
struct Light {
    glm::vec3 position;
    glm::vec3 intensity;
};

// The G-buffer: what shading needs per pixel, stored by the visibility pass (geometry first).
// Here: the visible triangle (-1: background), its depth and its albedo.
struct GBuffer {
    int width = 0, height = 0;
    std::vector<int32_t> triangle;
    std::vector<float> depth;
    std::vector<glm::vec3> albedo;
};

// The shading model (given; forward and deferred both call it, so their pictures are equal):
// a Lambertian surface facing the viewer, lit by every light, at pixel (x, y) of depth `depth`.
glm::vec3 shadeSample(const glm::vec3& albedo, int x, int y, float depth,
                      const std::vector<Light>& lights);

// Task 38.7: the deferred lighting pass: every pixel of the G-buffer that holds a triangle is
// shaded once with shadeSample from what the G-buffer stores for that pixel; background pixels
// get `background`. Returns the picture as width * height linear RGB values, row-major, and
// counts the shadeSample calls in `shaded`.
std::vector<glm::vec3> shadeDeferred(const GBuffer& gbuffer, const std::vector<Light>& lights,
                                     const glm::vec3& background, int64_t& shaded);

} // namespace gpu
