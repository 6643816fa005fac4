// Lab 38-gpu-architecture: unit tests, each against values worked by hand in its comment.
#include "support.h"

#include <algorithm>
#include <set>

using namespace gpu;
using namespace gputest;

namespace {
ScreenTriangle pixels(double x0, double y0, double x1, double y1, double x2, double y2,
                      float depth = 0.5f) {
    return {
        {toFixedPoint(x0, y0), toFixedPoint(x1, y1), toFixedPoint(x2, y2)}, depth, glm::vec3(1.0f)};
}
std::set<std::pair<int, int>> coveredSet(const TriangleSetup& s) {
    std::set<std::pair<int, int>> out;
    for (int j = s.y0; j <= s.y1; ++j)
        for (int i = s.x0; i <= s.x1; ++i)
            if (s.covers(i, j)) out.insert({i, j});
    return out;
}
} // namespace

// ---------------------------------------------------------------- Task 38.1

// The triangle (0, 0), (4, 0), (0, 4) pixels, i.e. (0, 0), (1024, 0), (0, 1024) in 1/256 pixel,
// wound so that w > 0 inside (area (1024)(1024) > 0: no swap). Edge k runs from corner k + 1
// to corner k + 2; w = dx (py - ay) - dy (px - ax) at p = (256 i + 128, 256 j + 128):
//   edge 0, (4, 0) -> (0, 4): dx = -1024, dy = 1024, a = -dy 256 = -262144, b = dx 256 =
//     -262144, c = dx (128 - 0) - dy (128 - 1024) = 786432; it runs down-left: neither top
//     nor left, so c = 786431;
//   edge 1, (0, 4) -> (0, 0): dx = 0, dy = -1024 (up: a left edge): a = 262144, b = 0,
//     c = 0 - (-1024)(128 - 0) = 131072;
//   edge 2, (0, 0) -> (4, 0): dx = 1024, dy = 0 (right along the top: a top edge): a = 0,
//     b = 262144, c = 1024 * 128 = 131072.
TEST(Unit, Task1_EdgeEquationsOfARightTriangle) {
    const TriangleSetup s = setupTriangle(pixels(0, 0, 4, 0, 0, 4));
    const int64_t e[3][3] = {{-262144, -262144, 786431}, {262144, 0, 131072}, {0, 262144, 131072}};
    for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(s.edge[size_t(k)].a, e[k][0]) << "edge " << k << "'s a: -dy * 256 (§15.6)";
        EXPECT_EQ(s.edge[size_t(k)].b, e[k][1]) << "edge " << k << "'s b: dx * 256";
        EXPECT_EQ(s.edge[size_t(k)].c, e[k][2])
            << "edge " << k
            << "'s c: w at pixel (0, 0)'s centre (128, 128), less 1 when the "
               "edge is neither top nor left (the top-left rule, §15.6)";
    }
}

// Its pixel box: centres (i + 1/2) from 0 to 4 are i = 0..3. Its covered pixels: centres with
// x + y < 4 strictly, since the long edge is a right edge: i + j < 3, 6 pixels; the four
// centres exactly on it (i + j = 3) are outside.
TEST(Unit, Task1_PixelBoxAndCoverage) {
    const TriangleSetup s = setupTriangle(pixels(0, 0, 4, 0, 0, 4));
    EXPECT_EQ(s.x0, 0);
    EXPECT_EQ(s.y0, 0);
    EXPECT_EQ(s.x1, 3);
    EXPECT_EQ(s.y1, 3);
    const auto c = coveredSet(s);
    EXPECT_EQ(c.size(), 6u) << "pixels with i + j < 3; a centre on the long edge (a right "
                               "edge) is outside by the top-left rule (§15.6)";
    EXPECT_FALSE(s.covers(3, 0)) << "centre (3.5, 0.5) is on the right edge: not covered";
    EXPECT_TRUE(s.covers(0, 0)) << "centre (0.5, 0.5) is inside";
    EXPECT_TRUE(s.covers(1, 1)) << "centre (1.5, 1.5) is inside";
}

// A box that starts between centres: (2.6, 1.4), (7.5, 1.4), (2.6, 6.0): the first centre at
// or right of 2.6 is 3.5 (i = 3); the last at or left of 7.5 is 7.5 itself (i = 7); rows from
// 1.5 (j = 1) to 5.5 (j = 5).
TEST(Unit, Task1_PixelBoxOfCentres) {
    const TriangleSetup s = setupTriangle(pixels(2.6, 1.4, 7.5, 1.4, 2.6, 6.0));
    EXPECT_EQ(s.x0, 3) << "first pixel whose centre i + 1/2 >= 2.6";
    EXPECT_EQ(s.x1, 7) << "last pixel whose centre i + 1/2 <= 7.5";
    EXPECT_EQ(s.y0, 1);
    EXPECT_EQ(s.y1, 5);
}

// Either winding covers the same pixels.
TEST(Unit, Task1_EitherWinding) {
    const TriangleSetup a = setupTriangle(pixels(1.2, 0.7, 9.9, 3.1, 4.4, 8.8));
    const TriangleSetup b = setupTriangle(pixels(1.2, 0.7, 4.4, 8.8, 9.9, 3.1));
    EXPECT_FALSE(coveredSet(a).empty());
    EXPECT_EQ(coveredSet(a), coveredSet(b))
        << "a clockwise and a counter-clockwise triangle must cover the same pixels: swap two "
           "corners when the signed area is negative (§15.6)";
}

// A 4 x 4 square of pixel centres' corners (0.5, 0.5) to (4.5, 4.5), cut along its diagonal:
// the diagonal passes through 3 centres, the square's sides through 16 more. By the top-left
// rule every centre on the diagonal belongs to exactly one of the two triangles, the top and
// left sides' centres are in, the right and bottom sides' out: 16 pixels, each exactly once.
TEST(Unit, Task1_SharedEdgeOwnedOnce) {
    const TriangleSetup a = setupTriangle(pixels(0.5, 0.5, 4.5, 0.5, 4.5, 4.5));
    const TriangleSetup b = setupTriangle(pixels(0.5, 0.5, 4.5, 4.5, 0.5, 4.5));
    int twice = 0, once = 0;
    for (int j = -1; j < 6; ++j)
        for (int i = -1; i < 6; ++i) {
            const int n = int(a.covers(i, j)) + int(b.covers(i, j));
            twice += n == 2, once += n == 1;
        }
    EXPECT_EQ(twice, 0) << "a centre on the shared edge covered by both triangles: the "
                           "top-left rule must give it to one (§15.6)";
    EXPECT_EQ(once, 16) << "pixels (0..3, 0..3), each once: no centre on the shared edge "
                           "lost, those on the top and left sides in, right and bottom out";
}

// Three corners on a line have zero area: nothing covered, an empty box.
TEST(Unit, Task1_ZeroAreaCoversNothing) {
    const TriangleSetup s = setupTriangle(pixels(1, 1, 3, 3, 6, 6));
    EXPECT_GT(s.x0, s.x1) << "a triangle of zero area gets an empty pixel box (x0 > x1)";
}

// ---------------------------------------------------------------- Task 38.2

// A 64 x 48 screen in 16-pixel tiles: 4 x 3 tiles. Boxes by hand: [16, 31] x [0, 15] is tile 1
// alone; [15, 16] x [0, 0] touches tiles 0 and 1; [0, 63] x [0, 47] is in all 12.
TEST(Unit, Task2_BinsByPixelBox) {
    const std::vector<TriangleSetup> t = {box(16, 0, 31, 15), box(15, 0, 16, 0), box(0, 0, 63, 47),
                                          box(31, 31, 32, 32)};
    const Bins b = binTriangles(t, 64, 48, 16);
    ASSERT_EQ(b.tilesX, 4);
    ASSERT_EQ(b.tilesY, 3);
    ASSERT_EQ(b.tiles.size(), 12u);
    EXPECT_EQ(b.tiles[0], (std::vector<int32_t>{1, 2}))
        << "tile 0 holds triangle 1, whose box ends on the tile's last column (15): a box "
           "touching a tile's edge is in that tile (§38.8.2)";
    EXPECT_EQ(b.tiles[1], (std::vector<int32_t>{0, 1, 2}))
        << "tile 1 holds triangles 0 and 1 (its first column, 16, is in 1's box) and the "
           "backdrop: a box touching a tile's edge is in that tile (§38.8.2)";
    for (int k : {5, 6, 9, 10})
        EXPECT_EQ(b.tiles[size_t(k)], (std::vector<int32_t>{2, 3}))
            << "tile " << k
            << ": the box [31, 32]^2 touches the four tiles around (32, 32), "
               "first and last pixel both included";
}

// The tile count rounds up: 37 x 23 in 16-pixel tiles is 3 x 2, the last ones cut short.
TEST(Unit, Task2_TileCountRoundsUp) {
    const Bins b = binTriangles({box(36, 22, 36, 22)}, 37, 23, 16);
    EXPECT_EQ(b.tilesX, 3) << "ceil(37 / 16)";
    EXPECT_EQ(b.tilesY, 2) << "ceil(23 / 16)";
    ASSERT_EQ(b.tiles.size(), 6u);
    EXPECT_EQ(b.tiles[5], (std::vector<int32_t>{0})) << "the last pixel is in the last tile";
}

// The bins keep the submission order, so that equal depths resolve as a one-pass rasterizer
// resolves them (the first drawn wins).
TEST(Unit, Task2_KeepsSubmissionOrder) {
    const Bins b = binTriangles({box(0, 0, 9, 9), box(2, 2, 3, 3), box(0, 0, 1, 1)}, 8, 8, 4);
    EXPECT_EQ(b.tiles[0], (std::vector<int32_t>{0, 1, 2})) << "in the order submitted";
}

// ---------------------------------------------------------------- Task 38.3

// The staircase i >= 1, j >= 1, i + j <= 6 (15 pixels, box [1, 5]^2) on an 8 x 8 screen, one
// tile. Quads on even pixels, by hand (covered lanes of each):
//   rows 0-1: quad (0,0) 1 [(1,1)], (2,0) 2, (4,0) 2 [(4,1), (5,1)]
//   rows 2-3: (0,2) 2, (2,2) 4, (4,2) 1 [(4,2)]
//   rows 4-5: (0,4) 2 [(1,4), (1,5)], (2,4) 1 [(2,4)], (4,4) none: not launched
// 8 quads, 15 covered lanes, 32 - 15 = 17 helpers. Quads started at the box's corner (1, 1)
// instead would be 6 quads with 9 helpers.
TEST(Unit, Task3_QuadsAndHelperLanes) {
    const std::vector<TriangleSetup> t = {staircase()};
    FrameBuffers fb(8, 8);
    QuadStats s;
    rasterizeTile(oneTile(8, 8, 8, {0}), 0, t, fb, s);
    EXPECT_EQ(s.covered, 15) << "covered lanes: the pixels the triangle covers";
    EXPECT_EQ(s.quads, 8) << "quads launched: 2x2 blocks on EVEN pixel coordinates (the screen's "
                             "grid, not the triangle's box) with at least one covered lane "
                             "(6 if quads start at the box's corner) (§38.4)";
    EXPECT_EQ(s.helpers, 17) << "helper lanes: 4 per launched quad less the covered ones; "
                                "they run but write nothing (§38.4, §38.6.1)";
    EXPECT_EQ(s.depthPassed, 15);
    int written = 0;
    for (int32_t id : fb.triangle)
        written += id == 0;
    EXPECT_EQ(written, 15) << "only covered lanes write; helper lanes never do";
}

// Depth: strictly nearer wins, and at equal depth the first drawn stays.
TEST(Unit, Task3_DepthTest) {
    const std::vector<TriangleSetup> t = {fullBox(0, 0, 3, 3, 0.5f), fullBox(2, 2, 5, 5, 0.3f),
                                          fullBox(0, 0, 5, 5, 0.3f)};
    FrameBuffers fb(6, 6);
    QuadStats s;
    rasterizeTile(oneTile(6, 6, 6, {0, 1, 2}), 0, t, fb, s);
    EXPECT_EQ(fb.triangle[0], 2) << "pixel (0, 0): 0.3 is nearer than 0.5";
    EXPECT_EQ(fb.triangle[3 * 6 + 3], 1) << "pixel (3, 3): 1 and 2 both at 0.3; the first stays "
                                            "(strictly nearer wins)";
    EXPECT_EQ(fb.depth[3 * 6 + 3], 0.3f);
    EXPECT_EQ(s.depthPassed, 16 + 16 + (36 - 16)) << "fragments that passed the depth test";
}

// A tile writes only its own pixels: on a 8 x 4 screen in 4-pixel tiles, tile 1 is x 4..7.
TEST(Unit, Task3_OnlyItsOwnTile) {
    const std::vector<TriangleSetup> t = {fullBox(0, 0, 7, 3, 0.5f)};
    Bins b = binTriangles(t, 8, 4, 4);
    FrameBuffers fb(8, 4);
    QuadStats s;
    rasterizeTile(b, 1, t, fb, s);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 8; ++x)
            EXPECT_EQ(fb.triangle[size_t(y * 8 + x)], x >= 4 ? 0 : -1)
                << "pixel (" << x << ", " << y << "): clip the triangle's box to the tile";
    EXPECT_EQ(s.quads, 4) << "tile 1 has 4 quads";
}

// The sink hears every fragment that passes the depth test, in order, and no other.
TEST(Unit, Task3_FragmentsReachTheSink) {
    struct Log : FragmentSink {
        std::vector<std::array<int, 3>> got;
        void fragment(int x, int y, int32_t id) override { got.push_back({x, y, id}); }
    } log;
    const std::vector<TriangleSetup> t = {fullBox(0, 0, 1, 1, 0.5f), fullBox(0, 0, 1, 1, 0.7f)};
    FrameBuffers fb(2, 2);
    QuadStats s;
    rasterizeTile(oneTile(2, 2, 2, {0, 1}), 0, t, fb, s, &log);
    ASSERT_EQ(log.got.size(), 4u) << "triangle 1 is behind triangle 0: only 0's four fragments";
    for (const auto& g : log.got)
        EXPECT_EQ(g[2], 0);
}

// ---------------------------------------------------------------- Task 38.4

// Z order by hand: x = 3 = 011b, y = 5 = 101b: bit 0 x0 = 1, bit 1 y0 = 1, bit 2 x1 = 1,
// bit 3 y1 = 0, bit 4 x2 = 0, bit 5 y2 = 1: 100111b = 39.
TEST(Unit, Task4_MortonByHand) {
    EXPECT_EQ(mortonCode(0, 0), 0u);
    EXPECT_EQ(mortonCode(1, 0), 1u) << "x's bit 0 goes to bit 0";
    EXPECT_EQ(mortonCode(0, 1), 2u) << "y's bit 0 goes to bit 1";
    EXPECT_EQ(mortonCode(2, 0), 4u) << "x's bit 1 goes to bit 2, not bit 1 (interleave: 2k)";
    EXPECT_EQ(mortonCode(0, 2), 8u) << "y's bit 1 goes to bit 3 (2k + 1)";
    EXPECT_EQ(mortonCode(3, 5), 39u) << "interleave x into the even bits and y into the odd "
                                        "ones (§38.7.1)";
    EXPECT_EQ(mortonCode(0xffff, 0), 0x55555555u) << "all sixteen of x's bits, to the even bits";
    EXPECT_EQ(mortonCode(0, 0xffff), 0xaaaaaaaau) << "all sixteen of y's bits, to the odd bits";
}

// Addresses by hand: linear (3, 2) in an 8-wide texture is 2 * 8 + 3 = 19. Tiled (5, 6) in an
// 8-wide texture of 4x4 blocks: block (1, 1), number 1 * 2 + 1 = 3, so 3 * 16 = 48, plus row
// 6 mod 4 = 2 of it (8) plus column 5 mod 4 = 1: 57.
TEST(Unit, Task4_LayoutsByHand) {
    EXPECT_EQ(texelIndex(Layout::Linear, 3, 2, 8, 8), 19u) << "row after row: y width + x";
    EXPECT_EQ(texelIndex(Layout::Tiled, 5, 6, 8, 8), 57u)
        << "the block's number times 16, then the texel's place in its block, row by row";
    EXPECT_EQ(texelIndex(Layout::Tiled, 3, 3, 8, 8), 15u) << "the first block's last texel";
    EXPECT_EQ(texelIndex(Layout::Tiled, 4, 0, 8, 8), 16u) << "the second block's first texel";
    EXPECT_EQ(texelIndex(Layout::Morton, 3, 5, 8, 8), 39u) << "the Morton code of (x, y)";
}

// Each layout puts every texel of a 16 x 16 texture at its own place in 0..255.
TEST(Unit, Task4_EveryLayoutIsAPermutation) {
    for (Layout l : {Layout::Linear, Layout::Tiled, Layout::Morton}) {
        std::set<uint32_t> seen;
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 16; ++x) {
                const uint32_t i = texelIndex(l, x, y, 16, 16);
                EXPECT_LT(i, 256u);
                seen.insert(i);
            }
        EXPECT_EQ(seen.size(), 256u) << "layout " << int(l) << ": two texels in one place";
    }
}

// ---------------------------------------------------------------- Task 38.5

// Two sets of two 64-byte lines (4 lines). Address -> line -> set (line mod 2), by hand:
//   0 -> 0 -> set 0 miss; 64 -> 1 -> set 1 miss; 128 -> 2 -> set 0 miss (set 0: 2, 0);
//   0 hit (set 0: 0, 2); 256 -> 4 -> set 0 miss, evicts 2, the least recent (set 0: 4, 0);
//   128 miss, evicts 0 (set 0: 2, 4); 64 hit (set 1 untouched); 0 miss.
TEST(Unit, Task5_TwoWayByHand) {
    Cache c(CacheConfig{64, 4, 2});
    const uint64_t address[] = {0, 64, 128, 0, 256, 128, 64, 0};
    const bool hit[] = {false, false, false, true, false, false, true, false};
    for (size_t k = 0; k < 8; ++k)
        EXPECT_EQ(c.access(address[k]), hit[k])
            << "access " << k << " (address " << address[k]
            << "): the set is the LINE number (address / 64) mod 2, and a miss replaces the "
               "least recently used line (§38.7.2)";
    EXPECT_EQ(c.hits(), 2);
    EXPECT_EQ(c.misses(), 6);
}

// Bytes of one line share it: 64-byte lines, addresses 0..63 are one miss and 63 hits.
TEST(Unit, Task5_BytesOfALineShareIt) {
    Cache c(CacheConfig{64, 4, 1});
    for (uint64_t a = 0; a < 64; ++a)
        c.access(a);
    EXPECT_EQ(c.misses(), 1) << "a line is lineBytes bytes: address / lineBytes picks it";
    EXPECT_EQ(c.hits(), 63);
}

// Direct mapped, 4 lines of 64 bytes: lines 0..3 fall in sets 0..3 and all stay; taking the
// set from the byte address (address mod 4) would put them all in set 0.
TEST(Unit, Task5_SetFromTheLineNumber) {
    Cache c(CacheConfig{64, 4, 1});
    for (int round = 0; round < 2; ++round)
        for (uint64_t line = 0; line < 4; ++line)
            c.access(64 * line);
    EXPECT_EQ(c.misses(), 4) << "four lines, four sets: each set is (address / lineBytes) mod "
                                "sets, not address mod sets (§38.7.2)";
    EXPECT_EQ(c.hits(), 4);
}

// The graded claim: a column walk misses less in the tiled and Morton layouts. A 64 x 64
// texture of 4-byte texels, columns x = 0..3 walked top to bottom, one after another, through
// 16 fully associative 64-byte lines (1 KiB). By hand:
//   linear: a line is 16 texels of one row, so each step down is a new line: 64 misses per
//     column, and 64 lines do not fit in 16, so column 1 misses again: 256 misses, 0 hits.
//   tiled (4x4 blocks, one line each): column 0 crosses 16 blocks (16 misses, 48 hits); columns
//     1-3 use the same 16 blocks, all still held: 16 misses, 240 hits.
//   Morton: 16 consecutive codes are an aligned 4x4 block: the same as tiled.
TEST(Unit, Task5_TiledLayoutMissesLessOnColumns) {
    std::vector<std::array<int, 2>> walk;
    for (int x = 0; x < 4; ++x)
        for (int y = 0; y < 64; ++y)
            walk.push_back({x, y});
    const CacheConfig c{64, 16, 16};
    const int64_t expected[3] = {256, 16, 16};
    for (Layout l : {Layout::Linear, Layout::Tiled, Layout::Morton}) {
        Cache cache(c);
        for (const auto& t : walk)
            cache.access(4 * uint64_t(texelIndex(l, t[0], t[1], 64, 64)));
        EXPECT_EQ(cache.misses(), expected[int(l)])
            << "layout " << int(l)
            << " (0 linear, 1 tiled, 2 Morton): misses of four column "
               "walks (§38.7.1-38.7.2)";
    }
}

// ---------------------------------------------------------------- Task 38.6

// 4 lanes, then-side 3 instructions, else-side 5, by hand:
//   all take it: 3 issued, 12 busy of 12 slots: fraction 1;
//   T F T F: both sides issued, 8; busy 2*3 + 2*5 = 16 of 32: 0.5;
//   two groups, TTTT FFFF: 3 + 5 = 8 issued, 12 + 20 = 32 busy of 32: 1 (no group diverges);
//   6 lanes TTTT TF: 3 + (3 + 5) = 11 issued; busy 12 + 8 = 20; slots 4 * 11 = 44.
TEST(Unit, Task6_DivergenceByHand) {
    struct Case {
        std::vector<bool> takes;
        int64_t issued, active, slots;
    } cases[] = {{{true, true, true, true}, 3, 12, 12},
                 {{true, false, true, false}, 8, 16, 32},
                 {{true, true, true, true, false, false, false, false}, 8, 32, 32},
                 {{true, true, true, true, true, false}, 11, 20, 44}};
    for (const Case& c : cases) {
        const DivergenceStats d = runBranch(c.takes, 4, 3, 5);
        EXPECT_EQ(d.issued, c.issued) << "a group issues a side when ANY of its lanes takes it";
        EXPECT_EQ(d.active, c.active) << "busy lanes: each lane on its own side only";
        EXPECT_EQ(d.slots, c.slots) << "slots: the group's full width for every instruction "
                                       "issued, idle lanes included (§38.7.3)";
    }
}

// ---------------------------------------------------------------- Task 38.7

// A 3 x 2 G-buffer (not square, so that rows and columns cannot be confused) with pixels
// (1, 0), (0, 1) and (2, 1) covered, each with its own albedo and depth.
TEST(Unit, Task7_ShadesEachPixelFromItsOwnSample) {
    GBuffer g;
    g.width = 3, g.height = 2;
    g.triangle = {-1, 4, -1, 7, -1, 9};
    g.depth = {0, 0.25f, 0, 0.5f, 0, 0.75f};
    g.albedo = {glm::vec3(0), {1, 0, 0}, glm::vec3(0), {0, 1, 0}, glm::vec3(0), {0, 0, 1}};
    const std::vector<Light> lights = {{{1, 1, 10}, {300, 200, 100}}, {{0, 2, 5}, {50, 50, 50}}};
    const glm::vec3 background(0.1f, 0.2f, 0.3f);
    int64_t shaded = -1;
    const auto image = shadeDeferred(g, lights, background, shaded);
    ASSERT_EQ(image.size(), 6u);
    EXPECT_EQ(shaded, 3) << "one shadeSample per covered pixel, none for the background";
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x) {
            const size_t p = size_t(y * 3 + x);
            const glm::vec3 want =
                g.triangle[p] < 0 ? background : shadeSample(g.albedo[p], x, y, g.depth[p], lights);
            EXPECT_EQ(image[p], want) << "pixel (" << x << ", " << y
                                      << "): shade from THIS pixel's G-buffer entry "
                                         "(index y * width + x) at its own (x, y) (§38.8.1)";
        }
}
