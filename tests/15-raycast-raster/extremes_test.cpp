// Lab 15 extremes: numerical stability at the edges of the input domain. Each test names the
// failure it guards against.
#include "support.h"

#include <cg/compare.h>
#include <cg/rng.h>
#include <gtest/gtest.h>
#include <numbers>

using namespace lab15;
using namespace lab15test;

namespace {

// Rays from inside a closed icosphere through each vertex and each edge midpoint: the rays
// most likely to slip between triangles.
int missesFromInside(glm::dvec3 offset, glm::dvec3 from) {
    const Mesh m = icosphere(2);
    cg::Scene s;
    addMesh(s, m, offset);
    std::vector<glm::dvec3> targets = m.vertices;
    for (auto [a, b, c] : m.faces)
        for (auto [i, j] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}})
            targets.push_back(0.5 * (m.vertices[size_t(i)] + m.vertices[size_t(j)]));
    int misses = 0;
    for (const glm::dvec3& t : targets)
        misses += !closestHit(s, Ray<double>{from + offset, (t + offset) - (from + offset)});
    return misses;
}

// Guards against: rays slipping through shared vertices and edges of a closed mesh (a test
// that is not watertight, such as Moller-Trumbore with an epsilon, misses some).
TEST(Extremes, Task2_ClosedMeshLeaksNoRaysThroughVerticesOrEdges) {
    EXPECT_EQ(missesFromInside({0, 0, 0}, {0, 0, 0}), 0) << "rays from the centre escaped";
    EXPECT_EQ(missesFromInside({0, 0, 0}, {0.1, -0.2, 0.05}), 0) << "rays from off-centre escaped";
}

// Guards against: watertightness lost far from the origin, where coordinates are large and
// their differences small (the scene moved 1e5-1e7 from the origin, in double).
TEST(Extremes, Task2_ClosedMeshFarFromTheOriginLeaksNoRays) {
    for (double d : {1e5, 1e6, 1e7})
        EXPECT_EQ(missesFromInside({d, -0.5 * d, 0.25 * d}, {0.1, -0.2, 0.05}), 0)
            << "the icosphere moved " << d << " from the origin";
}

// Guards against: tiny or thin triangles seen at grazing incidence being missed, or hit with
// a wrong distance (cancellation in the determinant).
TEST(Extremes, Task2_TinyAndSliverTrianglesAtGrazingIncidenceAreHit) {
    const double s = 1e-3;
    const glm::dvec3 p0{0, 0, 0}, p1{s, 0, 0}, p2{0, s, 0};
    const glm::dvec3 centroid = (p0 + p1 + p2) / 3.0;
    for (double grazing : {1e-2, 1e-4, 1e-6}) { // radians above the plane
        const glm::dvec3 dir{std::cos(grazing), 0.0, -std::sin(grazing)};
        const glm::dvec3 origin = centroid - 10.0 * dir;
        const auto h = intersectTriangle(Ray<double>{origin, dir}, p0, p1, p2);
        ASSERT_TRUE(h.has_value()) << "missed at " << grazing << " rad above the surface";
        EXPECT_NEAR(h->t, 10.0, 1e-6) << "at " << grazing << " rad";
    }
    // A sliver 1e6 times longer than wide, hit at its middle from straight above.
    const auto h = intersectTriangle(Ray<double>{{0.5, 1e-7, 1}, {0, 0, -1}}, glm::dvec3(0, 0, 0),
                                     glm::dvec3(1, 0, 0), glm::dvec3(0.5, 1e-6, 0));
    ASSERT_TRUE(h.has_value()) << "missed the sliver";
    EXPECT_NEAR(h->t, 1.0, 1e-12);
}

// Guards against: zero-area triangles being hit (a division by a zero determinant gives NaN or
// infinite distances and weights).
TEST(Extremes, Task2_DegenerateTrianglesAreNeverHit) {
    const Ray<double> r{{0.25, 0.0, 1}, {0, 0, -1}};
    EXPECT_FALSE(
        intersectTriangle(r, glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(0.5, 0, 0)))
        << "three collinear points";
    EXPECT_FALSE(intersectTriangle(r, glm::dvec3(0.25, 0, 0), glm::dvec3(0.25, 0, 0),
                                   glm::dvec3(0.25, 0, 0)))
        << "three equal points";
}

// Guards against: shadow acne far from the origin, where a fixed epsilon is smaller than the
// rounding error of the hit point (scene at 1e4-1e7, shadow rays spawned from eye-ray hits).
TEST(Extremes, Task4_NoSelfShadowingFarFromTheOrigin) {
    for (double d : {0.0, 1e4, 1e5, 1e6, 1e7}) {
        const glm::dvec3 offset{d, 0.5 * d, -0.3 * d};
        cg::Scene s;
        addMesh(s, icosphere(1), offset);
        cg::Camera cam;
        cam.position = offset + glm::dvec3(0.3, 0.4, 3.0);
        cam.target = offset;
        const glm::dvec3 light = offset + glm::dvec3(0.2, 0.3, 4.0); // near the eye: all lit
        int hits = 0, selfShadowed = 0;
        for (int y = 0; y < 32; ++y)
            for (int x = 0; x < 32; ++x) {
                const auto h = closestHit(s, eyeRay(cam, 32, 32, x + 0.5, y + 0.5));
                if (!h) continue;
                const cg::Triangle& t = s.triangles[size_t(h->triangle)];
                const glm::dvec3 p =
                    h->weights.x * t.p[0] + h->weights.y * t.p[1] + h->weights.z * t.p[2];
                glm::dvec3 n = glm::normalize(glm::cross(t.p[1] - t.p[0], t.p[2] - t.p[0]));
                if (glm::dot(n, light - p) <= 0) continue; // faces away from the light
                ++hits;
                selfShadowed += occluded(s, shadowRayOrigin(p, n), light);
            }
        EXPECT_GT(hits, 100);
        EXPECT_EQ(selfShadowed, 0) << "shadow acne with the scene " << d
                                   << " from the origin: the offset must grow with the "
                                      "coordinates (§15.4.8)";
    }
}

// Guards against: a light at grazing incidence or exactly in the plane giving NaN or negative
// radiance.
TEST(Extremes, Task3_GrazingAndCoincidentLightsStayFiniteAndNonNegative) {
    cg::Material m;
    m.glossy = glm::vec3(0.1f);
    m.shininess = 1000;
    cg::PointLight l;
    for (glm::dvec3 pos : {glm::dvec3(1, 0, 1e-12), glm::dvec3(1, 0, 0), glm::dvec3(1e8, 0, 1)}) {
        l.position = pos;
        const glm::vec3 L = shadePointLight(l, m, {0, 0, 0}, {0, 0, 1}, {-1, 0, 1e-9});
        for (int c = 0; c < 3; ++c) {
            EXPECT_TRUE(std::isfinite(L[c]) && L[c] >= 0.0f)
                << "light at " << pos.x << ", " << pos.z << ": " << L[c];
        }
    }
}

// Every pixel of the image covered by exactly one triangle of `mesh`: no holes, no doubles.
void expectCoveredOnce(const std::vector<std::array<ScreenVertex, 3>>& mesh, int w, int h,
                       const char* what) {
    std::vector<int> count(size_t(w * h), 0);
    FrameBuffers fb(w, h);
    for (const auto& t : mesh) {
        fb.clear();
        rasterizeTriangle(t, 0, fb);
        for (size_t i = 0; i < count.size(); ++i)
            count[i] += fb.triangle[i] == 0;
    }
    int holes = 0, doubles = 0;
    for (int c : count) {
        holes += c == 0;
        doubles += c > 1;
    }
    EXPECT_EQ(holes, 0) << what << ": pixels no triangle covers (cracks along shared edges)";
    EXPECT_EQ(doubles, 0) << what
                          << ": pixels covered twice; on a shared edge the top-left "
                             "rule gives a pixel centre to exactly one triangle "
                             "(Task 15.5; Pineda 1988)";
}

// A grid of (n + 1)^2 vertices over [-4, w + 4] x [-4, h + 4], each quad split in two; with
// `jitter` > 0 the inner vertices move randomly (the mesh stays valid).
std::vector<std::array<ScreenVertex, 3>> gridMesh(int n, int w, int h, double jitter,
                                                  bool snapToCentres) {
    cg::Rng rng(7);
    std::vector<glm::dvec2> v;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            glm::dvec2 p{-4 + (w + 8.0) * i / n, -4 + (h + 8.0) * j / n};
            if (snapToCentres) p = glm::floor(p) + 0.5; // vertices and edges on pixel centres
            if (i > 0 && j > 0 && i < n && j < n)
                p += jitter * glm::dvec2(rng.uniformDouble() - 0.5, rng.uniformDouble() - 0.5);
            v.push_back(p);
        }
    std::vector<std::array<ScreenVertex, 3>> out;
    auto at = [&](int i, int j) {
        return ScreenVertex{v[size_t(j * (n + 1) + i)], 0.5, 1.0, glm::dvec3(1, 0, 0)};
    };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            out.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            out.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    return out;
}

// Guards against: holes and double coverage along shared edges (a `>= 0` test without the
// fill rule covers pixel centres on an edge twice; a `> 0` test covers them never).
TEST(Extremes, Task7_SharedEdgesCoverEveryPixelExactlyOnce) {
    expectCoveredOnce(gridMesh(8, 48, 40, 0.0, true), 48, 40,
                      "a regular mesh with edges through pixel centres");
    expectCoveredOnce(gridMesh(12, 48, 40, 2.5, false), 48, 40, "a jittered mesh");
    // A fan of slivers around one vertex on a pixel centre.
    std::vector<std::array<ScreenVertex, 3>> fan;
    const glm::dvec2 c{20.5, 20.5};
    const int spokes = 64;
    for (int k = 0; k < spokes; ++k) {
        const double a0 = 2 * std::numbers::pi * k / spokes,
                     a1 = 2 * std::numbers::pi * (k + 1) / spokes;
        auto rim = [&](double a) { return c + 60.0 * glm::dvec2(std::cos(a), std::sin(a)); };
        const glm::dvec2 p0 = k == 0 ? rim(a0) : fan.back()[2].position; // shared exactly
        fan.push_back({ScreenVertex{c, 0.5, 1, {}}, ScreenVertex{p0, 0.5, 1, {}},
                       ScreenVertex{k + 1 == spokes ? fan[0][1].position : rim(a1), 0.5, 1, {}}});
    }
    expectCoveredOnce(fan, 40, 40, "a fan of 64 slivers around a pixel centre");
}

// Guards against: zero-area triangles covering pixels (a division by zero area).
TEST(Extremes, Task7_DegenerateTrianglesCoverNothing) {
    FrameBuffers fb(16, 16);
    rasterizeTriangle({ScreenVertex{{1.5, 1.5}, 0, 1, {}}, ScreenVertex{{8.5, 8.5}, 0, 1, {}},
                       ScreenVertex{{12.5, 12.5}, 0, 1, {}}},
                      1, fb);
    rasterizeTriangle({ScreenVertex{{4.5, 4.5}, 0, 1, {}}, ScreenVertex{{4.5, 4.5}, 0, 1, {}},
                       ScreenVertex{{4.5, 4.5}, 0, 1, {}}},
                      2, fb);
    for (int32_t id : fb.triangle)
        EXPECT_EQ(id, -1);
}

// A scene built to hurt: a floor through the eye's position that runs far behind it, a
// triangle wholly behind the eye, one that crosses the near plane, zero-area triangles.
cg::Scene tortureScene() {
    cg::Scene s;
    s.camera.position = {0, 1, 0};
    s.camera.target = {0, 0.8, -1};
    s.camera.zNear = 0.1;
    s.materials.push_back(cg::Material{});
    s.lights.push_back({{0.5, 3, -1}, glm::vec3(300.0f)});
    auto tri = [&](glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
        cg::Triangle t;
        t.p[0] = a;
        t.p[1] = b;
        t.p[2] = c;
        const glm::dvec3 n = glm::cross(b - a, c - a);
        for (auto& nk : t.n)
            nk = glm::length(n) > 0 ? glm::normalize(n) : glm::dvec3(0, 1, 0);
        s.triangles.push_back(t);
    };
    tri({-50, 0, 50}, {50, 0, 50}, {50, 0, -50}); // the floor, from behind the eye to far ahead
    tri({-50, 0, 50}, {50, 0, -50}, {-50, 0, -50});
    tri({-1, 0.5, 2}, {1, 0.5, 2}, {0, 2, 2});              // behind the eye
    tri({-0.3, 0.6, 0.5}, {0.3, 0.6, -3}, {-0.4, 1.3, -2}); // crosses the near plane
    tri({0, 1, -2}, {1, 1, -2}, {2, 1, -2});                // collinear
    tri({0.2, 0.7, -1}, {0.2, 0.7, -1}, {0.2, 0.7, -1});    // a point
    return s;
}

// Guards against: triangles that cross the near plane or lie behind the eye being drawn wrong
// (divided by w <= 0 they wrap around the screen); the rasterizer must agree with the ray
// caster, which has no near plane to trip over.
TEST(Extremes, Task6_TrianglesThroughTheNearPlaneAndBehindTheEye) {
    const cg::Scene s = tortureScene();
    const RenderOptions o = small(true);
    const cg::Image cast = renderRaycast(s, o), raster = renderRaster(s, o);
    cg::CompareThresholds agree;
    agree.failPerChannel = 2.0 / 255;
    agree.maxFailFraction = 0.002;
    agree.hardCap = 1.0;
    const cg::CompareResult r = cg::compareImages(cast, raster, agree);
    if (r.passed) return;
    // The evidence for a clipping mistake: the two agree where no triangle crosses the near
    // plane (the default scene) and disagree only here.
    const cg::Scene plain = defaultScene();
    const bool agreeElsewhere =
        cg::compareImages(renderRaycast(plain, o), renderRaster(plain, o), agree).passed;
    ADD_FAILURE() << r.failingPixels << " of " << r.totalPixels
                  << " pixels differ between ray casting and rasterization of triangles through "
                     "the near plane and behind the eye"
                  << (agreeElsewhere
                          ? "; on the default scene, where none crosses the near plane, they "
                            "agree: clip in homogeneous coordinates before dividing by w "
                            "(§15.6.3)"
                          : "; they disagree on the default scene too, where none crosses the "
                            "near plane, so the cause is not the clipper: see what "
                            "Images.Task8_RasterAgreesWithRaycast says");
}

// Guards against: drawing what lies between the eye and the near plane (fragments with z / w
// below -1), which a clipper that skips the near plane lets through even when the parts behind
// the eye are cut away.
TEST(Extremes, Task6_NothingNearerThanTheNearPlaneIsDrawn) {
    cg::Scene s = tortureScene();
    s.camera.zNear = 0.5; // the crossing triangle reaches to within 0.5 of the eye
    const auto screen = projectToScreen(s, 160, 120);
    FrameBuffers fb(160, 120);
    rasterizeAll(screen, fb);
    long covered = 0, tooNear = 0;
    for (size_t i = 0; i < fb.depth.size(); ++i) {
        if (fb.triangle[i] < 0) continue;
        ++covered;
        tooNear += fb.depth[i] < -1.0f - 1e-5f;
    }
    EXPECT_GT(covered, 1000);
    EXPECT_EQ(tooNear, 0) << "fragments nearer than the near plane (z / w < -1): clip in "
                             "homogeneous coordinates against z >= -w (§15.6.3)";
}

// Guards against: a NaN or infinite pixel anywhere (0/0 weights, a zero normal, 1/w at w = 0).
TEST(Extremes, Task8_NoNanOrInfinitePixels) {
    const cg::Scene s = tortureScene();
    for (bool raster : {false, true}) {
        const cg::Image image =
            raster ? renderRaster(s, small(true)) : renderRaycast(s, small(true));
        long bad = 0;
        for (float v : image.data)
            bad += !std::isfinite(v);
        EXPECT_EQ(bad, 0) << (raster ? "rasterizer" : "ray caster");
    }
}

} // namespace
