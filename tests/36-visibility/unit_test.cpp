// Lab 36-visibility: unit and image tests. Test names carry the task ids of
// handouts/36-visibility.md (Task1_ is Task 36.1). Expected values are worked out in the
// comments, or come from GLM's packing, float's own rounding, the tests' own ray-plane count
// (support.h) or Embree (cg/mesh.h), never from the solution.
#include "support.h"

using namespace visibility;
using namespace vistest;

// ---------------------------------------------------------------- Task 36.1: depth encodings

// d = f (distance - n) / ((f - n) distance): 0 at n, 1 at f; at distance 2n with n = 1, f = 3:
// 3 (2 - 1) / (2 * 2) = 3/4.
TEST(Unit, Task1_WindowDepthAtKnownDistances) {
    EXPECT_NEAR(windowDepth(1, 1, 3), 0.0, 1e-15) << "d must be 0 at the near plane (§36.3)";
    EXPECT_NEAR(windowDepth(3, 1, 3), 1.0, 1e-15) << "d must be 1 at the far plane (§36.3)";
    EXPECT_NEAR(windowDepth(2, 1, 3), 0.75, 1e-15)
        << "d at twice the near distance with f = 3n is 3/4: d is hyperbolic in the distance, "
           "f (distance - n) / ((f - n) distance), not linear (§36.3)";
    for (double dist : {0.7, 1.5, 40.0, 9000.0})
        EXPECT_NEAR(windowDepth(dist, 0.5, 1e4), double(referenceDepth(dist, 0.5L, 1e4L)), 1e-14)
            << "distance " << dist << ", near 0.5, far 1e4 (§36.3)";
}

// The fixed encodings against glm::packUnorm (16 bits) and the exact rounding (24 bits).
TEST(Unit, Task1_FixedPointMatchesGlmPackUnorm) {
    for (double d : {0.0, 1.0, 0.5, 0.25, 1.0 / 3, 0.999999, 1e-7, 0.7071, 0.123456789}) {
        EXPECT_EQ(encodeDepth(Encoding::Fixed16, d), referenceCode(Encoding::Fixed16, d))
            << "d = " << d << ": 16-bit fixed is round(d (2^16 - 1)), as glm::packUnorm1x16; "
            << "a scale of 2^16 instead of 2^16 - 1 forgets the 2^n - 1 scale and 1 no longer "
               "fits (§36.3.1)";
        EXPECT_EQ(encodeDepth(Encoding::Fixed24, d), referenceCode(Encoding::Fixed24, d))
            << "d = " << d << ": 24-bit fixed is round(d (2^24 - 1)); a scale of 2^24 forgets the "
            << "2^n - 1 scale, truncation instead of rounding is off by one half the time "
               "(§36.3.1)";
    }
}

TEST(Unit, Task1_FixedPointClampsToTheRange) {
    EXPECT_EQ(encodeDepth(Encoding::Fixed16, -0.01), 0.0)
        << "d below 0 (a corner a little before the near plane) must clamp to code 0; rounding "
           "without clamping stores a negative code (§36.3.1)";
    EXPECT_EQ(encodeDepth(Encoding::Fixed24, 1.25), 16777215.0)
        << "d above 1 must clamp to 2^24 - 1, the largest code; rounding without clamping "
           "overflows the 24 bits (§36.3.1)";
}

TEST(Unit, Task1_FloatEncodingsAreFloatsOwnRounding) {
    for (double d : {0.0, 1.0, 0.5, 1.0 / 3, 0.999999, 1e-7, 0.99999999, 0.7071}) {
        EXPECT_EQ(encodeDepth(Encoding::Float32, d), double(float(d)))
            << "d = " << d << ": a float buffer stores d rounded to the nearest float (§36.3.1)";
        EXPECT_EQ(encodeDepth(Encoding::ReversedFloat, d), double(float(1.0 - d)))
            << "d = " << d << ": reversed depth stores 1 - d, rounded to a float (§36.3.1)";
    }
}

// Two distances 0.1% apart, far from the eye (near 1, far 1e6): d is within 1e-8 of 1 for both,
// one float step there is 6e-8, so a float stores them alike; 1 - d is near 1e-5, where a
// float's steps are 1e-12, so reversed depth keeps them apart.
TEST(Unit, Task1_ReversedFloatSeparatesWhatFloatCannot) {
    const double d1 = double(referenceDepth(1e5L, 1.0L, 1e6L)),
                 d2 = double(referenceDepth(1.001e5L, 1.0L, 1e6L));
    EXPECT_EQ(encodeDepth(Encoding::Float32, d1), encodeDepth(Encoding::Float32, d2))
        << "float d near 1 has steps of 2^-24: both distances store the same code (§36.3.1)";
    EXPECT_TRUE(nearer(Encoding::ReversedFloat, encodeDepth(Encoding::ReversedFloat, d1),
                       encodeDepth(Encoding::ReversedFloat, d2)))
        << "reversed float must keep the nearer of two distances 0.1% apart at 1e5 nearer: "
           "store 1 - d (not d) and compare with > (§36.3.1)";
}

TEST(Unit, Task1_NearerComparesTheRightWay) {
    for (Encoding e : {Encoding::Fixed16, Encoding::Fixed24, Encoding::Float32})
        EXPECT_TRUE(nearer(e, 10, 20) && !nearer(e, 20, 10) && !nearer(e, 10, 10))
            << "with d stored, a smaller code is nearer, and equal codes are not (§36.3)";
    EXPECT_TRUE(nearer(Encoding::ReversedFloat, 0.75, 0.25))
        << "reversed depth stores 1 - d: the larger code is nearer; reversed z with the "
           "comparison not flipped draws nothing, since no code is below the cleared 0 "
           "(§36.3.1)";
    EXPECT_FALSE(nearer(Encoding::ReversedFloat, 0.25, 0.75) ||
                 nearer(Encoding::ReversedFloat, 0.5, 0.5))
        << "reversed: a smaller code is farther, equal codes are not nearer (§36.3.1)";
}

// ---------------------------------------------------------------- Task 36.2: the rasterizer

// Two triangles sharing the diagonal of a 4 x 4 buffer: the diagonal x + y = 4 passes through
// four sample points; the top-left rule gives them to exactly one of the two.
TEST(Unit, Task2_SharedEdgeCoveredOnce) {
    SampleBuffer a = clearedBuffer(4, 4, 1, Encoding::Float32, kBackground);
    SampleBuffer b = a;
    rasterize({screenTriangle({0, 0, 0.5}, {4, 0, 0.5}, {0, 4, 0.5}, 1)}, a);
    rasterize({screenTriangle({4, 0, 0.5}, {4, 4, 0.5}, {0, 4, 0.5}, 2)}, b);
    int inA = 0, inB = 0, both = 0, neither = 0;
    for (std::size_t k = 0; k < 16; ++k) {
        inA += a.id[k] == 1;
        inB += b.id[k] == 2;
        both += a.id[k] == 1 && b.id[k] == 2;
        neither += a.id[k] != 1 && b.id[k] != 2;
    }
    EXPECT_EQ(both, 0) << "samples on a shared edge drawn twice: a sample on an edge belongs to "
                          "the triangle only when it is a top or left edge (lab 15, §15.6)";
    EXPECT_EQ(neither, 0) << "samples on a shared edge drawn by neither triangle (a gap): take "
                             "the edge samples of top and left edges (lab 15, §15.6)";
    EXPECT_EQ(inA, 6) << "the upper-left triangle: 6 samples strictly inside, its hypotenuse "
                         "is a right edge";
    EXPECT_EQ(inB, 10) << "the lower-right triangle: 6 inside and the 4 on its top-left edge";
}

TEST(Unit, Task2_EitherWindingIsDrawn) {
    SampleBuffer a = clearedBuffer(4, 4, 2, Encoding::Float32, kBackground);
    SampleBuffer b = a;
    rasterize({screenTriangle({0.3, 0.2, 0.5}, {3.7, 0.9, 0.5}, {1.1, 3.6, 0.5}, 1)}, a);
    rasterize({screenTriangle({0.3, 0.2, 0.5}, {1.1, 3.6, 0.5}, {3.7, 0.9, 0.5}, 1)}, b);
    EXPECT_EQ(a.id, b.id) << "the two windings of one triangle must cover the same samples (the "
                             "rasterizer draws both; culling is Task 36.4's)";
    EXPECT_GT(std::count(a.id.begin(), a.id.end(), 1), 20);
}

// Corner depths 0.2, 0.4, 0.9: at the sample (1.5, 1.5) the barycentric weights of the corners
// (0, 0), (6, 0), (0, 6) are 1/2, 1/4, 1/4, so d = 0.1 + 0.1 + 0.225 = 0.425.
TEST(Unit, Task2_DepthIsInterpolatedAndEncoded) {
    for (const EncodingInfo& e : kEncodings) {
        SampleBuffer b = clearedBuffer(6, 6, 1, e.encoding, kBackground);
        rasterize({screenTriangle({0, 0, 0.2}, {6, 0, 0.4}, {0, 6, 0.9}, 3)}, b);
        EXPECT_EQ(b.id[1 * 6 + 1], 3);
        EXPECT_NEAR(b.depth[1 * 6 + 1], referenceCode(e.encoding, 0.425),
                    e.encoding == Encoding::Fixed16 || e.encoding == Encoding::Fixed24 ? 0.0 : 1e-7)
            << e.what << ": the sample at (1.5, 1.5) must store encodeDepth of d interpolated "
            << "by the barycentric weights (d is affine on the screen, §36.3)";
        EXPECT_EQ(b.depth[5 * 6 + 5], clearDepth(e.encoding))
            << "a sample no triangle covers keeps the cleared depth";
    }
}

TEST(Unit, Task2_DepthTestKeepsTheNearer) {
    for (const EncodingInfo& e : kEncodings) {
        SampleBuffer b = clearedBuffer(4, 4, 1, e.encoding, kBackground);
        rasterize({screenTriangle({0, 0, 0.3}, {8, 0, 0.3}, {0, 8, 0.3}, 1),
                   screenTriangle({0, 0, 0.6}, {8, 0, 0.6}, {0, 8, 0.6}, 2)},
                  b);
        EXPECT_EQ(b.id[0], 1) << e.what << ": the nearer triangle (d = 0.3) drawn first must "
                              << "stay when a farther one (d = 0.6) is drawn over it: the depth "
                              << "test is nearer(encoding, new, stored) (§36.3)";
        SampleBuffer c = clearedBuffer(4, 4, 1, e.encoding, kBackground);
        rasterize({screenTriangle({0, 0, 0.3}, {8, 0, 0.3}, {0, 8, 0.3}, 1),
                   screenTriangle({0, 0, 0.6}, {8, 0, 0.6}, {0, 8, 0.6}, 2)},
                  c, false);
        EXPECT_EQ(c.id[0], 2) << "with depthTest false the last triangle drawn wins (§36.4)";
    }
}

// A near triangle covers the left quarter of pixel (1, 1) (the edge at x = 1.3, 4 x 4 samples),
// then a far one covers the whole pixel: each sample keeps its own nearest, so the pixel is 1/4
// near (red) and 3/4 far (green). One depth per pixel (the first sample's) would turn the far
// one away from all 16 and leave 3/4 background.
TEST(Unit, Task2_DepthTestPerSample) {
    SampleBuffer b = clearedBuffer(3, 3, 4, Encoding::Float32, glm::vec3(0.0f));
    rasterize(
        {screenTriangle({-10, -10, 0.2}, {1.3, -10, 0.2}, {1.3, 20, 0.2}, 1, glm::vec3(1, 0, 0)),
         screenTriangle({-10, -10, 0.6}, {20, -10, 0.6}, {-10, 20, 0.6}, 2, glm::vec3(0, 1, 0))},
        b);
    const glm::vec3 p = resolve(b)[1 * 3 + 1];
    EXPECT_NEAR(p.x, 0.25f, 1e-6f) << "the near quarter of the pixel";
    EXPECT_NEAR(p.y, 0.75f, 1e-6f)
        << "the far triangle must win the three quarters the near one does not cover: the depth "
           "test is per sample, before the resolve averages; one depth per pixel is a depth "
           "resolved before the samples (§36.9.1)";
}

// The default scene with no culling at one sample a pixel: the nearest triangle at each pixel
// centre is the one Embree's ray finds (cg::meshHits). They may differ on an edge, where
// Embree's test and the top-left rule decide a sample on the edge differently. The scene goes
// through clipping (36.5), so this is that task's check.
TEST(Unit, Task5_NearestTriangleMatchesEmbree) {
    const Triangles scene = readScene(dataFile("scene.txt"));
    const cg::Camera camera = sceneCamera();
    const int w = 96, h = 72;
    const SampleBuffer b =
        renderDepthBuffer(scene, camera, w, h, 1, Encoding::Float32, Culling{false, false});
    const std::vector<cg::MeshHit> hits = cg::meshHits(asMesh(scene), camera, w, h);
    int differ = 0;
    for (std::size_t k = 0; k < hits.size(); ++k)
        differ += b.id[k] != hits[k].triangle;
    EXPECT_LE(differ, int(0.01 * w * h))
        << differ << " of " << w * h << " pixels see another triangle than Embree's ray through "
        << "the pixel centre: check the depth test (nearer, Task 36.1) and the interpolation of "
           "d (§36.3), and that samples sit at pixel centres for n = 1 (§36.9.1)";
}

// ---------------------------------------------------------------- Task 36.3: the resolve

TEST(Unit, Task3_ResolveIsTheMeanOfTheSamples) {
    SampleBuffer b = clearedBuffer(2, 1, 2, Encoding::Float32, glm::vec3(0.0f));
    // Pixel 0: samples 0.1, 0.2, 0.3, 0.6 (mean 0.3); pixel 1: one sample 1 (mean 0.25).
    b.colour[0] = glm::vec3(0.1f);
    b.colour[1] = glm::vec3(0.2f);
    b.colour[2] = glm::vec3(0.3f);
    b.colour[3] = glm::vec3(0.6f);
    b.colour[6] = glm::vec3(1.0f);
    const std::vector<glm::vec3> p = resolve(b);
    ASSERT_EQ(p.size(), 2u) << "one colour a pixel, not a sample";
    EXPECT_NEAR(p[0].x, 0.3f, 1e-6f)
        << "a pixel is the mean of its n x n = 4 samples; dividing by n instead of n * n "
           "doubles it (§36.9.1)";
    EXPECT_NEAR(p[1].x, 0.25f, 1e-6f) << "pixel 1's samples are entries 4 to 7 (§36.9.1)";
}

// A vertical edge at x = 1.3 through pixel 1 of a row, 4 x 4 samples: sample columns at
// 1.125, 1.375, ... so one of four is covered: the pixel is 1/4 the triangle's colour.
TEST(Unit, Task3_EdgePixelIsItsCoverage) {
    SampleBuffer b = clearedBuffer(3, 3, 4, Encoding::Float32, glm::vec3(0.0f));
    rasterize(
        {screenTriangle({-10, -10, 0.5}, {1.3, -10, 0.5}, {1.3, 20, 0.5}, 1, glm::vec3(1.0f))}, b);
    const std::vector<glm::vec3> p = resolve(b);
    EXPECT_NEAR(p[1 * 3 + 1].x, 0.25f, 1e-6f)
        << "with 4 x 4 samples, an edge at x = 1.3 covers one column of pixel 1: 1/4 of the "
           "colour; samples at i / n instead of (i + 1/2) / n cover two (§36.9.1)";
    EXPECT_NEAR(p[1 * 3 + 0].x, 1.0f, 1e-6f);
    EXPECT_NEAR(p[1 * 3 + 2].x, 0.0f, 1e-6f);
}

// ---------------------------------------------------------------- Task 36.4: culling

TEST(Unit, Task4_FrustumCullingOfWhollyOutside) {
    using V = glm::dvec4;
    EXPECT_TRUE(outsideFrustum({V(2, 0, 0, 1), V(3, 1, 0, 1), V(1.5, -1, 0, 1)}))
        << "all three corners beyond x = w: outside (§36.5.1)";
    EXPECT_TRUE(outsideFrustum({V(0, 0, -3, 1), V(0.2, 0, -1.5, 1), V(0, 0.2, -2, 1)}))
        << "all three before the near plane z = -w: outside (§36.5.1)";
    EXPECT_FALSE(outsideFrustum({V(0, 0, 0, 1), V(3, 0, 0, 1), V(0, 3, 0, 1)}))
        << "a corner inside: not culled (§36.5.1)";
    // Each corner outside some plane, but not all outside the same one: the triangle covers the
    // frustum's corner and must not be culled.
    EXPECT_FALSE(outsideFrustum({V(3, -0.5, 0, 1), V(-0.5, 3, 0, 1), V(3, 3, 0, 1)}))
        << "each corner is outside a different plane (x = w or y = w) and the triangle crosses "
           "the view: culling needs all three beyond one plane (§36.5.1)";
}

TEST(Unit, Task4_BackfaceCullingInWorldSpace) {
    const Triangle front{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, glm::vec3(1.0f), 0};
    EXPECT_FALSE(facesAway(front, {0.2, 0.2, 5}))
        << "counter-clockwise seen from +z, eye at +z: a front face; culled, the test has the "
           "wrong winding (§36.6)";
    EXPECT_TRUE(facesAway(front, {0.2, 0.2, -5}))
        << "the same triangle seen from -z: its back (§36.6); the wrong winding flips both";
    EXPECT_TRUE(facesAway(front, {3, 3, 0})) << "the eye in the triangle's plane: edge on, culled";
    // Seen off-axis: the triangle's normal is perpendicular to the view direction (0, 0, -1)
    // from an eye at the origin, but the eye is in front of it. A test against the view
    // direction (or the camera's -z axis) instead of the vector to the eye culls it.
    const Triangle side{{2, -1, -4}, {2, 1, -4}, {2, -1, -6}, glm::vec3(1.0f), 1};
    EXPECT_FALSE(facesAway(side, {0, 0, 0}))
        << "a triangle at x = 2 facing -x, seen from the origin: its front faces the eye though "
           "its normal is perpendicular to the view direction; test with (eye - a) . n, in "
           "world space, not with the view direction (§36.6)";
}

// scene.txt: one clockwise triangle (back-facing), one far to the left (outside), one reaching
// behind the eye (clipped), and the rest drawn whole: culling (36.4) and clipping (36.5)
// counted together, so Task 36.5's check.
TEST(Unit, Task5_CullingCountsOfTheScene) {
    const Triangles scene = readScene(dataFile("scene.txt"));
    CullCounts k;
    (void)toScreen(scene, sceneCamera(), 96, 72, Culling{}, &k);
    EXPECT_EQ(k.input, 13);
    EXPECT_EQ(k.backfacing, 1) << "scene.txt has one clockwise triangle facing the eye (§36.6)";
    EXPECT_EQ(k.outside, 1) << "scene.txt has one triangle wholly left of the view (§36.5.1)";
    EXPECT_EQ(k.clippedAway, 0);
}

// ---------------------------------------------------------------- Task 36.5: clipping

TEST(Unit, Task5_InsideIsUnchanged) {
    using V = glm::dvec4;
    const std::array<V, 3> t = {V(0, 0, 0, 1), V(0.5, 0, 0.2, 1), V(0, 0.5, -0.2, 1)};
    const std::vector<V> p = clipToFrustum(t);
    ASSERT_EQ(p.size(), 3u) << "a triangle inside the frustum must come back whole (§36.5.2)";
    for (int i = 0; i < 3; ++i)
        EXPECT_EQ(p[std::size_t(i)], t[std::size_t(i)]) << "corner " << i << " moved";
}

// The triangle (0, 0), (4, 0), (0, 4) at w = 1, z = 0: the part with x, y <= 1 is the unit
// square's quarter [0, 1]^2, a quadrilateral of area 1.
TEST(Unit, Task5_ClipsToTheSquare) {
    using V = glm::dvec4;
    const std::vector<V> p = clipToFrustum({V(0, 0, 0, 1), V(4, 0, 0, 1), V(0, 4, 0, 1)});
    ASSERT_EQ(p.size(), 4u) << "clipped by x = w and y = w the triangle leaves a square; cut each "
                               "edge where w - x (or w - y) is 0, between its ends (§36.5.3)";
    double area = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const V& a = p[i];
        const V& b = p[(i + 1) % p.size()];
        area += a.x * b.y - b.x * a.y;
        EXPECT_LE(a.x, a.w + 1e-12);
        EXPECT_LE(a.y, a.w + 1e-12);
    }
    EXPECT_NEAR(std::abs(area) / 2, 1.0, 1e-12)
        << "the part inside is [0, 1]^2: cut each edge where w - x (or w - y) is 0 (§36.5.2)";
}

TEST(Unit, Task5_WhollyOutsideLeavesNothing) {
    using V = glm::dvec4;
    EXPECT_TRUE(clipToFrustum({V(2, 0, 0, 1), V(3, 0, 0, 1), V(2, 1, 0, 1)}).empty())
        << "nothing of a triangle beyond x = w is left (§36.5.2)";
}

// ---------------------------------------------------------------- Task 36.6: the painter's order

// Looking down -z from the origin. A: corners at distances 1, 2, 9 (centroid 4); B: 5, 6, 7
// (centroid 6). By the farthest corner A (9) goes first; by the centroid B would.
TEST(Unit, Task6_SortsByTheFarthestCorner) {
    const Triangle a{{0, 0, -1}, {1, 0, -2}, {0, 1, -9}, glm::vec3(1.0f), 0};
    const Triangle b{{0, 0, -5}, {1, 0, -6}, {0, 1, -7}, glm::vec3(1.0f), 1};
    const Triangle c{{0, 0, -3}, {1, 0, -3}, {0, 1, -3}, glm::vec3(1.0f), 2};
    const Triangles order = painterOrder({c, b, a}, {0, 0, 0}, {0, 0, -1});
    ASSERT_EQ(order.size(), 3u);
    EXPECT_TRUE(order[0].id == 0 && order[1].id == 1 && order[2].id == 2)
        << "got ids " << order[0].id << ", " << order[1].id << ", " << order[2].id
        << "; want 0, 1, 2: farthest corner first (A at 9, B at 7, C at 3). Sorting by the "
           "centroid puts B first; nearest first draws the far ones last (§36.4.1)";
}

TEST(Unit, Task6_TiesKeepTheirOrder) {
    Triangles same;
    for (int i = 0; i < 5; ++i)
        same.push_back({{0, 0, -4}, {1, 0, -4}, {0, 1, -4}, glm::vec3(1.0f), i});
    const Triangles order = painterOrder(same, {0, 0, 0}, {0, 0, -1});
    for (int i = 0; i < 5; ++i)
        EXPECT_EQ(order[std::size_t(i)].id, i) << "equal keys keep their order: a stable sort";
}

// ---------------------------------------------------------------- Task 36.7: BSP

// The plane x = 1 through the triangle (0, 0, 0), (3, 0, 0), (0, 3, 0): the part in front
// (x > 1) is the triangle (1, 0), (3, 0), (1, 2), area 2; the part behind has area 4.5 - 2.
TEST(Unit, Task7_SplitsAStraddlingTriangle) {
    const Triangle t{{0, 0, 0}, {3, 0, 0}, {0, 3, 0}, glm::vec3(0.5f), 7};
    Triangles front, back;
    splitTriangle(t, Plane{{1, 0, 0}, 1}, front, back);
    auto area = [](const Triangles& ts) {
        double s = 0;
        for (const Triangle& p : ts)
            s += glm::length(glm::cross(p.b - p.a, p.c - p.a)) / 2;
        return s;
    };
    EXPECT_EQ(front.size() + back.size(), 3u)
        << "a straddling triangle with no corner on the plane becomes 3 pieces (§36.4.3); "
           "dropping pieces leaves holes in bsp.png";
    EXPECT_NEAR(area(front), 2.0, 1e-12) << "the part with x > 1 has area 2 (§36.4.3)";
    EXPECT_NEAR(area(back), 2.5, 1e-12)
        << "the part with x < 1 has area 2.5: a BSP that drops the straddling triangle's "
           "pieces on one side leaves it out (§36.4.3)";
    for (const Triangle& p : front) {
        EXPECT_GE(std::min({p.a.x, p.b.x, p.c.x}), 1 - 1e-12) << "a front piece behind the plane";
        EXPECT_EQ(p.id, 7) << "pieces keep the triangle's id";
        EXPECT_GT(glm::cross(p.b - p.a, p.c - p.a).z, 0) << "pieces keep the winding";
    }
    for (const Triangle& p : back) {
        EXPECT_LE(std::max({p.a.x, p.b.x, p.c.x}), 1 + 1e-12) << "a back piece in front";
        EXPECT_GT(glm::cross(p.b - p.a, p.c - p.a).z, 0) << "pieces keep the winding";
    }
}

TEST(Unit, Task7_WholeTrianglesGoToTheirSide) {
    const Triangle t{{2, 0, 0}, {3, 0, 0}, {2, 3, 0}, glm::vec3(0.5f), 1};
    Triangles front, back;
    splitTriangle(t, Plane{{1, 0, 0}, 1}, front, back);
    EXPECT_TRUE(front.size() == 1 && back.empty()) << "wholly in front: one piece, in front";
    front.clear();
    splitTriangle(t, Plane{{-1, 0, 0}, -1}, front, back);
    EXPECT_TRUE(front.empty() && back.size() == 1) << "wholly behind: one piece, behind";
}

// The three sticks of scene.txt overlap cyclically: by the BSP order the picture is the
// depth buffer's, pixel for pixel but for edges.
TEST(Unit, Task7_BspOrderMatchesTheDepthBuffer) {
    const Triangles sticks = cyclicSticks();
    const cg::Camera camera = sceneCamera();
    const SampleBuffer z = renderDepthBuffer(sticks, camera, 96, 72, 1, Encoding::Float32);
    const SampleBuffer bsp =
        renderInOrder(bspBackToFront(buildBsp(sticks), camera.position), camera, 96, 72, 1);
    EXPECT_LE(idDifference(z, bsp), 0.003)
        << "the BSP order must draw far to near from the eye: at each node the side the eye is "
           "not on, the node, then the eye's side; check the split pieces too (§36.4.3)";
}

// ---------------------------------------------------------------- Images

namespace {
const char* kSceneHint = "the scene by the depth buffer with 2 x 2 samples a pixel: check the "
                         "rasterizer (Task 36.2), the resolve (Task 36.3), culling (36.4) and "
                         "clipping (36.5) first";
}

// Through every stage up to clipping: Task 36.5's picture.
TEST(Images, Task5_Scene) {
    const Triangles scene = readScene(dataFile("scene.txt"));
    cg::testing::expectMatchesReference(
        "scene", picture(renderDepthBuffer(scene, sceneCamera(), 128, 96, 2, Encoding::Float32)),
        kSceneHint);
}

TEST(Images, Task6_Painter) {
    const Triangles scene = readScene(dataFile("scene.txt"));
    const cg::Camera camera = sceneCamera();
    const glm::dvec3 forward = viewDirection(camera);
    cg::testing::expectMatchesReference(
        "painter",
        picture(renderInOrder(painterOrder(scene, camera.position, forward), camera, 128, 96, 2)),
        "the painter's order (farthest corner first, §36.4.1): the sticks' cycle is drawn wrong "
        "on purpose; if the wall or the floor covers the sticks, check the sort's direction");
}

TEST(Images, Task7_Bsp) {
    const Triangles scene = readScene(dataFile("scene.txt"));
    const cg::Camera camera = sceneCamera();
    cg::testing::expectMatchesReference(
        "bsp",
        picture(
            renderInOrder(bspBackToFront(buildBsp(scene), camera.position), camera, 128, 96, 2)),
        "the BSP order (§36.4.3) should look like scene.png: holes mean split pieces were "
        "dropped, a wrong overlap a wrong side at some node");
}
