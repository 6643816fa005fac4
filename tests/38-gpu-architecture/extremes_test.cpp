// Lab 38-gpu-architecture: extremes (handouts/README.md: triangles spanning many tiles, tiny
// triangles; the 1x1 and non-multiple-of-tile screens) and bad input. Each test names
// the failure it guards against. The scenes are tests/38-gpu-architecture/scenes/*.txt, each
// held to lab 15's rasterizer (lab15/*.ids).
#include "support.h"

#include <limits>

using namespace gpu;
using namespace gputest;

namespace {
void expectLab15(const std::string& stem, std::vector<int> tiles) {
    const Scene s = loadScene(testsPath("scenes/" + stem + ".txt"));
    const Ids lab15 = readIds(testsPath("lab15/" + stem + ".ids"));
    for (int tile : tiles)
        EXPECT_TRUE(sameIds(lab15, binnedIds(s, tile),
                            stem + " in " + std::to_string(tile) + "-pixel tiles"));
}
} // namespace

// ---------------------------------------------------------------- Task 38.1

// Guards against: a shared edge through pixel centres owned by both triangles or by neither (a
// fill rule missing or reversed), in a whole mesh at one depth.
TEST(Extremes, Task1_SharedEdgesOwnedOnce) {
    const Scene s = loadScene(testsPath("scenes/shared-edges.txt"));
    const std::vector<TriangleSetup> t = setupAll(s.triangles);
    int twice = 0;
    for (int j = 0; j < s.height; ++j)
        for (int i = 0; i < s.width; ++i) {
            int n = 0;
            for (const TriangleSetup& u : t)
                n += u.covers(i, j);
            twice += n > 1;
        }
    EXPECT_EQ(twice, 0) << "pixel centres covered by two triangles of one mesh: the top-left "
                           "rule gives each to exactly one (§15.6)";
}

// Guards against: a sliver far from the origin, or a corner at +-1e5 pixels, overflowing the
// edge equations (64 bits hold (2^25)^2 * 4 with room to spare).
TEST(Extremes, Task1_FarCorners) {
    // The long edge is x + y = 10^4: pixel (0, 0) is far inside, (6e4, 6e4) beyond it.
    const ScreenTriangle t{
        {toFixedPoint(-9e4, -9e4), toFixedPoint(1e5, -9e4), toFixedPoint(-9e4, 1e5)},
        0.5f,
        glm::vec3(1)};
    const TriangleSetup s = setupTriangle(t);
    EXPECT_TRUE(s.covers(0, 0)) << "the screen's corner is deep inside this triangle";
    EXPECT_FALSE(s.covers(60000, 60000)) << "beyond the long edge";
}

// ---------------------------------------------------------------- Task 38.2

// Guards against: a big triangle binned only into the tiles its corners fall in (a triangle
// larger than the screen has no corner on it) and slivers crossing the screen.
TEST(Extremes, Task2_TriangleSpanningEveryTile) {
    const Scene s = loadScene(testsPath("scenes/spanning.txt"));
    const Bins b = binTriangles(setupAll(s.triangles), s.width, s.height, 8);
    ASSERT_EQ(b.tiles.size(), size_t(13 * 9));
    for (size_t k = 0; k < b.tiles.size(); ++k)
        ASSERT_FALSE(b.tiles[k].empty() || b.tiles[k][0] != 0)
            << "tile " << k
            << " lacks the backdrop, which covers the whole screen: bin by the "
               "pixel box clamped to the screen, every tile from first to last (§38.8.2)";
}

// Guards against: a triangle wholly off the screen (or of zero area) binned anyway (or into a
// tile index out of range).
TEST(Extremes, Task2_OffScreenAndEmptyInNoBin) {
    const std::vector<TriangleSetup> t = {box(-20, -20, -1, -1), box(40, 0, 50, 5), box(5, 5, 4, 4),
                                          box(0, 30, 3, 40)};
    const Bins b = binTriangles(t, 32, 24, 16);
    for (const auto& list : b.tiles)
        EXPECT_TRUE(list.empty()) << "no triangle here touches the 32 x 24 screen";
}

// ---------------------------------------------------------------- Task 38.3

// The two scenes of Tasks 38.1 and 38.2's extremes through the whole tiled rasterizer, held to
// lab 15's picture. They are Task 38.3's, the last task they need: a student who has written
// 38.1 and 38.2 keeps those tasks' points while 38.3 is still to do.

// Guards against: a mesh's shared edges owned twice or never once the tiles cut them (a tile
// that tests the fill rule against its own corner instead of the pixel's centre).
TEST(Extremes, Task3_SharedEdgesAsLab15) { expectLab15("shared-edges", {2, 8, 16}); }

// Guards against: a triangle that spans every tile drawn in some tiles only, or twice at the
// tiles' seams.
TEST(Extremes, Task3_SpanningAsLab15) { expectLab15("spanning", {2, 8, 64}); }

// Guards against: lanes outside a 1x1 screen written (out of bounds), or not counted as
// helpers: the one quad has three lanes off the screen.
TEST(Extremes, Task3_OnePixelScreen) {
    expectLab15("one-pixel", {2, 16});
    const Scene s = loadScene(testsPath("scenes/one-pixel.txt"));
    QuadStats st;
    binnedIds(s, 2, &st);
    EXPECT_EQ(st.covered + st.helpers, 4 * st.quads);
    EXPECT_EQ(st.helpers, 3 * st.quads) << "on a 1x1 screen each launched quad has one lane on "
                                           "the screen and three helpers (§38.4)";
}

// Guards against: tiles of a screen that is a multiple of no tile size cut wrong (a last
// column or row of tiles lost, or read past the screen's edge).
TEST(Extremes, Task3_OddSizeScreen) {
    expectLab15("odd-size", {2, 4, 6, 16, 32, 64});
}

// Guards against: a triangle that covers no pixel centre still writing one (rounding its box
// outwards instead of to centres), and tiny triangles in quads of mostly helpers.
TEST(Extremes, Task3_SubpixelTriangles) {
    expectLab15("subpixel", {2, 8, 32});
    const Scene s = loadScene(testsPath("scenes/subpixel.txt"));
    QuadStats st;
    binnedIds(s, 8, &st);
    EXPECT_GT(double(st.helpers) / double(4 * st.quads), 0.6)
        << "tiny triangles cover one or two lanes of a quad: most lanes are helpers (§38.4)";
}

// ---------------------------------------------------------------- Task 38.4

// Guards against: a Morton code that loses x's or y's top bits (a spread of 8 bits, not 16).
TEST(Extremes, Task4_LargestCoordinates) {
    EXPECT_EQ(mortonCode(0xffff, 0xffff), 0xffffffffu);
    EXPECT_EQ(mortonCode(0x8000, 0), 0x40000000u) << "x's bit 15 goes to bit 30";
    EXPECT_EQ(mortonCode(0, 0x8000), 0x80000000u) << "y's bit 15 goes to bit 31";
}

// ---------------------------------------------------------------- Task 38.5

// Guards against: a fully associative cache (one set) indexed past its one set, and a
// direct-mapped one that keeps two lines in a set of one.
TEST(Extremes, Task5_FullyAssociativeAndDirectMapped) {
    Cache full(CacheConfig{64, 4, 4}); // one set of four
    for (uint64_t a : {0, 4096, 8192, 12288, 0, 4096, 8192, 12288})
        full.access(a);
    EXPECT_EQ(full.hits(), 4) << "four lines fit a fully associative cache of four, wherever "
                                 "they are";
    Cache direct(CacheConfig{64, 4, 1}); // four sets of one
    for (uint64_t a : {0, 256, 0, 256})
        direct.access(a);
    EXPECT_EQ(direct.hits(), 0) << "lines 0 and 4 share set 0 of a direct-mapped cache of four: "
                                   "each evicts the other";
}

// ---------------------------------------------------------------- Task 38.6

// Guards against: dividing by zero, or issuing instructions, for no lanes at all.
TEST(Extremes, Task6_NoLanes) {
    const DivergenceStats d = runBranch({}, 32, 10, 10);
    EXPECT_EQ(d.issued, 0);
    EXPECT_EQ(d.slots, 0);
}

// Guards against: one lane a group treated as no divergence at all: a width of 1 never
// diverges (every slot busy), whatever the pattern.
TEST(Extremes, Task6_OneLaneGroups) {
    const DivergenceStats d = runBranch({true, false, false, true, false}, 1, 7, 2);
    EXPECT_EQ(d.issued, 7 + 2 + 2 + 7 + 2);
    EXPECT_EQ(d.active, d.slots) << "a group of one lane is never idle";
}

// ---------------------------------------------------------------- Task 38.7

// Guards against: shading background pixels (reading a triangle -1's albedo) or counting them.
TEST(Extremes, Task7_EmptyGBuffer) {
    GBuffer g;
    g.width = 2, g.height = 3;
    g.triangle.assign(6, -1);
    g.depth.assign(6, std::numeric_limits<float>::infinity());
    g.albedo.assign(6, glm::vec3(0));
    int64_t shaded = -1;
    const auto image = shadeDeferred(g, {{{1, 1, 1}, {1, 1, 1}}}, glm::vec3(0.5f), shaded);
    EXPECT_EQ(shaded, 0);
    ASSERT_EQ(image.size(), 6u);
    for (const glm::vec3& c : image)
        EXPECT_EQ(c, glm::vec3(0.5f)) << "background everywhere";
}

// ---------------------------------------------------------------- bad input

// Guards against: a tile size that lets a quad straddle two tiles (odd) or loops forever (0,
// negative): binTriangles refuses it with cg::InputError naming the size.
TEST(BadInput, Task2_RefusesABadTileSize) {
    for (int tile : {0, -4, 1, 7})
        cg::testing::expectRefused([&] { binTriangles({box(0, 0, 3, 3)}, 16, 16, tile); }, "tile",
                                   "tile size " + std::to_string(tile));
}
