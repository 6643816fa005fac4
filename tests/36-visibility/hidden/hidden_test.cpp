// Hidden variants of lab 36-visibility (instructor only: left out of the student release).
// Other ratios, cameras, triangles and planes than the visible tests use, so a submission that
// special-cases the visible cases loses these points.
#include "../support.h"

using namespace visibility;
using namespace vistest;

TEST(Hidden, Task5_OtherRatios) {
    for (const EncodingInfo& e : kEncodings)
        for (double ratio : {3e2, 3e3, 3e5}) {
            const ZFightScene s = zFightScene(ratio);
            const double got =
                zFightingFraction(renderDepthBuffer(s.triangles, s.camera, 40, 40, 1, e.encoding));
            EXPECT_NEAR(got, referenceZFighting(e.encoding, ratio, 40), 0.02)
                << "a hidden variant: " << e.what << " at far/near " << ratio << " (§36.3.1)";
        }
}

// The scene from another camera, above and to the right, with nothing culled.
TEST(Hidden, Task5_AnotherCamera) {
    const Triangles scene = readScene(dataFile("scene.txt"));
    cg::Camera camera = sceneCamera();
    camera.position = {1.5, 1.2, 3.5};
    camera.target = {0.2, -0.3, 0.0};
    const SampleBuffer b =
        renderDepthBuffer(scene, camera, 80, 64, 1, Encoding::Fixed24, Culling{false, false});
    const std::vector<cg::MeshHit> hits = cg::meshHits(asMesh(scene), camera, 80, 64);
    int differ = 0;
    for (std::size_t k = 0; k < hits.size(); ++k)
        differ += b.id[k] != hits[k].triangle;
    EXPECT_LE(differ, int(0.01 * 80 * 64)) << "a hidden variant: another camera, 24-bit depth";
}

// The triangle (-3, 0), (3, 0), (0, 3) at w = 1 leaves the rectangle [-1, 1] x [0, 1].
TEST(Hidden, Task5_ATriangleCutByThreePlanes) {
    using V = glm::dvec4;
    const std::vector<V> p = clipToFrustum({V(-3, 0, 0, 1), V(3, 0, 0, 1), V(0, 3, 0, 1)});
    ASSERT_EQ(p.size(), 4u) << "a hidden variant: cut by x = w, x = -w and y = w";
    double area = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
        area += p[i].x * p[(i + 1) % p.size()].y - p[(i + 1) % p.size()].x * p[i].y;
    EXPECT_NEAR(std::abs(area) / 2, 2.0, 1e-12) << "a hidden variant: the rectangle has area 2";
}

// A tilted plane through no corner: the pieces' areas add up to the triangle's.
TEST(Hidden, Task7_ATiltedPlane) {
    const Triangle t{{0, 0, 0}, {4, 1, 0.5}, {1, 3, -0.5}, glm::vec3(0.5f), 3};
    const glm::dvec3 n = glm::normalize(glm::dvec3(1, 1, 0.3));
    Triangles front, back;
    splitTriangle(t, Plane{n, 2.0}, front, back);
    auto area = [](const Triangle& p) { return glm::length(glm::cross(p.b - p.a, p.c - p.a)) / 2; };
    double sum = 0;
    for (const Triangles* side : {&front, &back})
        for (const Triangle& p : *side)
            sum += area(p);
    EXPECT_EQ(front.size() + back.size(), 3u) << "a hidden variant: a tilted plane";
    EXPECT_NEAR(sum, area(t), 1e-12) << "a hidden variant: the pieces cover the triangle";
}
