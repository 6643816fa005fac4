// Lab 36-visibility: the extremes of the input domain (handouts/36-visibility.md, "How you are
// graded"): near/far ratios up to 1e6, coplanar faces, triangles crossing the eye plane, a BSP
// split exactly through a corner; and bad input to the functions.
#include "support.h"

using namespace visibility;
using namespace vistest;

// Z-fighting measured by your pipeline against the tests' own count (support.h:
// referenceZFighting), for each encoding and near/far ratio: within 0.02 (the two disagree
// only where a rounding lands on a code's boundary). The encodings are Task 36.1's, but the
// picture goes through the rasterizer (36.2), culling (36.4) and clipping (36.5), so this and
// the next are Task 36.5's checks: no task's points wait on a later one.
TEST(Extremes, Task5_ZFightingPerEncodingAndRatio) {
    const int size = 48;
    for (const EncodingInfo& e : kEncodings)
        for (double ratio : {1e2, 1e4, 1e6}) {
            const ZFightScene s = zFightScene(ratio);
            const double got = zFightingFraction(
                renderDepthBuffer(s.triangles, s.camera, size, size, 1, e.encoding));
            const double want = referenceZFighting(e.encoding, ratio, size);
            EXPECT_NEAR(got, want, 0.02)
                << e.what << " at far/near " << ratio << ": the farther surface wins " << got
                << " of the pixels, the reference count " << want
                << "; reversed z storing d instead of 1 - d gives 1 (the farther always "
                   "wins), a fixed encoding without the 2^n - 1 scale or the clamp moves the "
                   "codes (§36.3.1)";
        }
}

// What the table says: at 1e6 reversed float is free of z-fighting and 16-bit fixed point is
// hopeless; at 1e2 every encoding but 16 bits keeps surfaces 0.1% apart.
TEST(Extremes, Task5_NearFarRatio1e6) {
    auto fighting = [](Encoding e, double ratio) {
        const ZFightScene s = zFightScene(ratio);
        return zFightingFraction(renderDepthBuffer(s.triangles, s.camera, 48, 48, 1, e));
    };
    EXPECT_LT(fighting(Encoding::ReversedFloat, 1e6), 0.01)
        << "reversed float at far/near 1e6 must keep surfaces 0.1% apart: store 1 - d in a "
           "float and compare with > (§36.3.1)";
    EXPECT_GT(fighting(Encoding::Fixed16, 1e6), 0.3)
        << "16-bit fixed at far/near 1e6 cannot separate surfaces 0.1% apart: fewer than half "
           "the codes being shared means the code is not round(d (2^16 - 1)) (§36.3.1)";
    for (Encoding e : {Encoding::Fixed24, Encoding::Float32, Encoding::ReversedFloat})
        EXPECT_LT(fighting(e, 1e2), 0.01) << "far/near 1e2 separates 0.1% with 24 bits (§36.3.1)";
}

// Two coplanar triangles with the same depths (one drawn over the other): with a strict test
// the first stays at every sample, in every encoding. A test with <= lets the second win, and
// rounding that differs between the two (a corner order changing the interpolation) speckles.
TEST(Extremes, Task2_CoplanarFacesFirstOneStays) {
    for (const EncodingInfo& e : kEncodings) {
        SampleBuffer b = clearedBuffer(8, 8, 2, e.encoding, kBackground);
        rasterize({screenTriangle({0.2, 0.1, 0.3}, {7.9, 0.4, 0.5}, {0.5, 7.7, 0.9}, 1),
                   screenTriangle({0.5, 7.7, 0.9}, {0.2, 0.1, 0.3}, {7.9, 0.4, 0.5}, 2)},
                  b);
        EXPECT_EQ(std::count(b.id.begin(), b.id.end(), 2), 0)
            << e.what << ": the second of two coplanar triangles won some samples; the depth "
            << "test must be strict (nearer), and d must come out the same for either corner "
            << "order (§36.3)";
        EXPECT_GT(std::count(b.id.begin(), b.id.end(), 1), 100);
    }
}

// A triangle reaching behind the eye: after clipping no corner has w <= 0, and the picture
// agrees with Embree's rays (which start at the near plane).
TEST(Extremes, Task5_TriangleCrossingTheEyePlane) {
    const cg::Camera camera = sceneCamera();
    const Triangles one = {
        {{-1.6, -1.0, 0.6}, {-1.3, -0.6, 6.0}, {-0.9, -1.0, 0.6}, glm::vec3(0.8f), 0}};
    const std::vector<ScreenTriangle> screen = toScreen(one, camera, 96, 72);
    ASSERT_FALSE(screen.empty()) << "the part in front of the near plane must be drawn (§36.5.3)";
    for (const ScreenTriangle& s : screen)
        for (const glm::dvec3& p : s.p) {
            EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
                << "a corner with w = 0 or below reached the divide: clip to the near plane "
                   "z = -w in clip space, before dividing by w (§36.5.3)";
            EXPECT_GE(p.z, -1e-9) << "a corner in front of the near plane (d < 0) after clipping";
        }
    const SampleBuffer b =
        renderDepthBuffer(one, camera, 96, 72, 1, Encoding::Float32, Culling{false, false});
    const std::vector<cg::MeshHit> hits = cg::meshHits(asMesh(one), camera, 96, 72);
    int differ = 0, covered = 0;
    for (std::size_t k = 0; k < hits.size(); ++k) {
        differ += b.id[k] != hits[k].triangle;
        covered += hits[k].triangle == 0;
    }
    EXPECT_GT(covered, 50);
    EXPECT_LE(differ, 12) << differ << " pixels differ from Embree's: the clipped polygon is "
                          << "not the part of the triangle inside the frustum (§36.5.3)";
}

// The plane x = 1 through the corner (1, 0, 0) of (1, 0, 0), (3, 2, 0), (-1, 2, 0): two pieces,
// one on each side, and no sliver of zero area.
TEST(Extremes, Task7_SplitExactlyThroughACorner) {
    const Triangle t{{1, 0, 0}, {3, 2, 0}, {-1, 2, 0}, glm::vec3(0.5f), 4};
    Triangles front, back;
    splitTriangle(t, Plane{{1, 0, 0}, 1}, front, back);
    ASSERT_EQ(front.size(), 1u) << "a plane through a corner cuts a triangle into 2, one a side "
                                   "(§36.4.3); 3 pieces mean a piece of zero area";
    ASSERT_EQ(back.size(), 1u);
    for (const Triangle* p : {&front[0], &back[0]})
        EXPECT_NEAR(glm::length(glm::cross(p->b - p->a, p->c - p->a)) / 2, 2.0, 1e-12)
            << "each half has area 2 (the plane splits the triangle's top edge at its middle)";
}

TEST(Extremes, Task7_CoplanarTrianglesShareANode) {
    const Triangles flat = {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, glm::vec3(0.5f), 0},
                            {{2, 0, 0}, {3, 0, 0}, {2, 1, 0}, glm::vec3(0.5f), 1},
                            {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}, glm::vec3(0.5f), 2}};
    const BspTree tree = buildBsp(flat);
    ASSERT_GE(tree.root, 0);
    EXPECT_EQ(tree.nodes[std::size_t(tree.root)].here.size(), 2u)
        << "a triangle in the root's plane belongs to the root (§36.4.3)";
    const Triangles order = bspBackToFront(tree, {0.2, 0.2, 5});
    ASSERT_EQ(order.size(), 3u) << "every triangle once in the order";
    EXPECT_EQ(order.back().id, 2) << "from z = 5 the triangle at z = 1 is nearest: last";
    EXPECT_EQ(bspBackToFront(tree, {0.2, 0.2, -5}).front().id, 2)
        << "from z = -5 the triangle at z = 1 is farthest: first";
}

// The painter's order draws the cyclic sticks wrong somewhere (no order of whole triangles is
// right); the BSP splits them and gets every pixel.
TEST(Extremes, Task6_CyclicOverlapDefeatsThePainter) {
    const Triangles sticks = cyclicSticks();
    const cg::Camera camera = sceneCamera();
    const glm::dvec3 forward = viewDirection(camera);
    const SampleBuffer z = renderDepthBuffer(sticks, camera, 96, 72, 1, Encoding::Float32);
    const SampleBuffer painter =
        renderInOrder(painterOrder(sticks, camera.position, forward), camera, 96, 72, 1);
    EXPECT_GT(idDifference(z, painter), 0.002)
        << "the three sticks overlap cyclically, so the painter's order must be wrong where "
           "the last one drawn passes under another (§36.4.1, §36.4.2)";
}

TEST(BadInput, Task2_NonFiniteCornersDrawNothing) {
    SampleBuffer b = clearedBuffer(4, 4, 1, Encoding::Float32, kBackground);
    rasterize({screenTriangle({0, 0, 0.5}, {kNaN, 0, 0.5}, {0, 4, 0.5}, 1),
               screenTriangle({0, 0, 0.5}, {1e300, 0, 0.5}, {0, 1e300, 0.5}, 2)},
              b);
    EXPECT_EQ(std::count(b.id.begin(), b.id.end(), 1), 0)
        << "a triangle with a NaN corner must draw nothing (its area is not finite)";
    EXPECT_EQ(std::count(b.id.begin(), b.id.end(), 2), 0)
        << "a triangle with corners at 1e300 has an infinite area: it must draw nothing rather "
           "than loop over a bounding box past the buffer";
}

TEST(BadInput, Task7_DegenerateTrianglesAreLeftOut) {
    const Triangles scene = {{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, glm::vec3(0.5f), 0},
                             {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, glm::vec3(0.5f), 1}};
    const Triangles order = bspBackToFront(buildBsp(scene), {0, 0, 5});
    ASSERT_EQ(order.size(), 1u) << "a triangle of zero area has no plane: leave it out";
    EXPECT_EQ(order[0].id, 1);
}
