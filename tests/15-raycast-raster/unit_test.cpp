// Lab 15 unit tests: each of your functions against an answer derived here.
#include "support.h"

#include <gtest/gtest.h>
#include <numbers>

using namespace lab15;

namespace {

constexpr double kPi = std::numbers::pi;

cg::Camera lookingDownMinusZ(double fovDegrees = 60) {
    cg::Camera c;
    c.position = {0, 0, 0};
    c.target = {0, 0, -1};
    c.verticalFovDegrees = fovDegrees;
    return c;
}

double angleBetween(glm::dvec3 a, glm::dvec3 b) {
    return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0));
}

// ---------------------------------------------------------------- 15.1 eye rays

TEST(Unit, Task1_CentreRayStartsAtTheEyeAndLooksAtTheTarget) {
    cg::Camera c;
    c.position = {1, 2, 3};
    c.target = {-2, 0, 1};
    const Ray<double> r = eyeRay(c, 64, 48, 32, 24);
    EXPECT_NEAR(glm::length(r.origin - c.position), 0.0, 1e-12) << "an eye ray starts at the eye";
    EXPECT_NEAR(angleBetween(r.direction, c.target - c.position), 0.0, 1e-9)
        << "the ray through the image centre must point at the target (§15.4.1)";
}

TEST(Unit, Task1_TopAndSideEdgesSpanTheFieldOfView) {
    const cg::Camera c = lookingDownMinusZ(60);
    const int w = 200, h = 100; // aspect 2
    const Ray<double> top = eyeRay(c, w, h, w / 2.0, 0.0);
    EXPECT_NEAR(angleBetween(top.direction, {0, 0, -1}), 30.0 * kPi / 180, 1e-9)
        << "the top edge of the image is half the vertical field of view above the axis";
    const Ray<double> side = eyeRay(c, w, h, 0.0, h / 2.0);
    EXPECT_NEAR(angleBetween(side.direction, {0, 0, -1}), std::atan(2.0 * std::tan(kPi / 6)), 1e-9)
        << "the field of view is vertical; horizontally the view window is aspect times wider";
    EXPECT_LT(side.direction.x, 0.0) << "x = 0 is the left edge of the image";
}

TEST(Unit, Task1_RowZeroIsAtTheTop) {
    const cg::Camera c = lookingDownMinusZ();
    EXPECT_GT(eyeRay(c, 64, 64, 32, 0.5).direction.y, 0.0)
        << "image upside down: row 0 is the top of the picture, so its rays point up (+y in "
           "camera space); image y grows downwards (§15.4.1)";
    EXPECT_LT(eyeRay(c, 64, 64, 32, 63.5).direction.y, 0.0);
}

// ---------------------------------------------------------------- 15.2 ray-triangle

const glm::dvec3 A{0, 0, 0}, B{1, 0, 0}, C{0, 1, 0}; // in the plane z = 0, facing +z

TEST(Unit, Task2_HitGivesDistanceAndBarycentricWeights) {
    const Ray<double> r{{0.25, 0.5, 2.0}, {0, 0, -0.5}}; // reaches z = 0 at t = 4
    const auto h = intersectTriangle(r, A, B, C);
    ASSERT_TRUE(h.has_value()) << "the ray passes through the triangle's interior";
    EXPECT_NEAR(h->t, 4.0, 1e-12) << "t is measured in units of the (unnormalized) direction";
    EXPECT_NEAR(h->b1, 0.25, 1e-12) << "b1 is the weight of p1 = (1, 0, 0): the point's x";
    EXPECT_NEAR(h->b2, 0.5, 1e-12) << "b2 is the weight of p2 = (0, 1, 0): the point's y";
}

TEST(Unit, Task2_BackFacesAreHitToo) {
    const Ray<double> r{{0.2, 0.2, -1.0}, {0, 0, 1}};
    const auto h = intersectTriangle(r, A, B, C);
    ASSERT_TRUE(h.has_value()) << "the renderers are two-sided: no back-face culling";
    EXPECT_NEAR(h->t, 1.0, 1e-12);
}

TEST(Unit, Task2_OutsideBehindAndParallelMiss) {
    EXPECT_FALSE(intersectTriangle(Ray<double>{{0.8, 0.8, 1}, {0, 0, -1}}, A, B, C))
        << "(0.8, 0.8) is outside the triangle: b1 + b2 > 1";
    EXPECT_FALSE(intersectTriangle(Ray<double>{{-0.1, 0.5, 1}, {0, 0, -1}}, A, B, C));
    EXPECT_FALSE(intersectTriangle(Ray<double>{{0.2, 0.2, 1}, {0, 0, 1}}, A, B, C))
        << "the triangle is behind the ray's origin: only t > 0 counts";
    EXPECT_FALSE(intersectTriangle(Ray<double>{{0.2, 0.2, 1}, {1, 0, 0}}, A, B, C))
        << "a ray parallel to the plane cannot hit it";
}

TEST(Unit, Task2_FloatAgreesWithDouble) {
    const Ray<float> r{{0.25f, 0.5f, 2.0f}, {0.01f, 0.02f, -1.0f}};
    const auto h = intersectTriangle(r, glm::vec3(A), glm::vec3(B), glm::vec3(C));
    ASSERT_TRUE(h.has_value());
    EXPECT_NEAR(h->t, 2.0f, 1e-5f);
    EXPECT_NEAR(h->b1, 0.27f, 1e-5f);
    EXPECT_NEAR(h->b2, 0.54f, 1e-5f);
}

// ---------------------------------------------------------------- 15.3 shading

cg::Material lambertian(float rho) {
    cg::Material m;
    m.diffuse = glm::vec3(rho);
    m.glossy = glm::vec3(0.0f);
    return m;
}

TEST(Unit, Task3_LambertianFollowsTheInverseSquareAndCosineLaws) {
    cg::PointLight light;
    light.position = {0, 2, 2}; // at distance sqrt(8), 45 degrees from the normal
    light.powerWatts = glm::vec3(100.0f);
    const glm::vec3 L = shadePointLight(light, lambertian(0.5f), {0, 0, 0}, {0, 0, 1}, {0, 0, 1});
    // E = Phi cos(theta) / (4 pi r^2); L = rho / pi * E.
    const double expected = 0.5 / kPi * 100.0 * std::cos(kPi / 4) / (4 * kPi * 8.0);
    EXPECT_NEAR(L.g, expected, 1e-6 * expected)
        << "radiance = rho/pi * Phi cos(theta) / (4 pi r^2) (§15.4.5-15.4.6)";
}

TEST(Unit, Task3_LightBehindTheSurfaceGivesNothing) {
    cg::PointLight light;
    light.position = {0, 1, -1}; // below the surface z = 0 whose normal is +z
    const glm::vec3 L = shadePointLight(light, lambertian(0.5f), {0, 0, 0}, {0, 0, 1}, {0, 0, 1});
    EXPECT_EQ(L, glm::vec3(0.0f))
        << "missing cosine clamp: a light behind the surface gives negative radiance unless "
           "cos(theta) is clamped at zero (§15.4.6)";
}

TEST(Unit, Task3_GlossyLobePeaksAtTheMirrorDirection) {
    cg::Material m;
    m.diffuse = glm::vec3(0.0f);
    m.glossy = glm::vec3(0.5f);
    m.shininess = 40;
    cg::PointLight light;
    light.position = {0, 1, 1};
    light.powerWatts = glm::vec3(100.0f);
    const glm::dvec3 mirror = glm::normalize(glm::dvec3(0, -1, 1));
    const glm::vec3 peak = shadePointLight(light, m, {0, 0, 0}, {0, 0, 1}, mirror);
    // At the mirror direction the halfway vector is the normal: cos(theta_h) = 1.
    const double E = 100.0 * std::cos(kPi / 4) / (4 * kPi * 2.0);
    EXPECT_NEAR(peak.r, 0.5 * (40 + 8) / (8 * kPi) * E, 1e-5)
        << "normalized Blinn-Phong: rho_s (s + 8) / (8 pi) cos(theta_h)^s";
    const glm::vec3 off = shadePointLight(light, m, {0, 0, 0}, {0, 0, 1},
                                          glm::normalize(glm::dvec3(0, 0, 1)));
    EXPECT_LT(off.r, 0.1f * peak.r) << "away from the mirror direction the lobe falls off";
}

// ---------------------------------------------------------------- 15.4 shadow-ray origins

TEST(Unit, Task4_OriginMovesAlongTheNormalByATinyAmount) {
    const glm::dvec3 p{0.3, 1.2, -0.7}, n = glm::normalize(glm::dvec3(1, 2, 2));
    const glm::dvec3 o = shadowRayOrigin(p, n);
    const glm::dvec3 d = o - p;
    EXPECT_GT(glm::dot(d, n), 0.0) << "the origin must move off the surface, to the normal's side";
    EXPECT_LT(glm::length(d), 1e-5) << "an offset this large would detach shadows from objects";
    EXPECT_NEAR(glm::length(glm::cross(d, n)), 0.0, 1e-3 * glm::length(d))
        << "move along the normal";
}

TEST(Unit, Task4_ShadowRaysDoNotHitTheirOwnSurface) {
    // A tilted triangle; points on it computed from barycentric weights, as the renderers do.
    const glm::dvec3 p0{-1, 0.1, -3}, p1{2, -0.3, -2.5}, p2{0.2, 1.7, -3.4};
    const glm::dvec3 n = glm::normalize(glm::cross(p1 - p0, p2 - p0));
    int selfHits = 0;
    for (int i = 1; i < 40; ++i)
        for (int j = 1; i + j < 40; ++j) {
            const double b1 = i / 40.0, b2 = j / 40.0;
            const glm::dvec3 p = (1 - b1 - b2) * p0 + b1 * p1 + b2 * p2;
            const glm::dvec3 light = p + 5.0 * n + glm::dvec3(0.3, 0.1, 0);
            const glm::dvec3 o = shadowRayOrigin(p, n);
            const auto h = intersectTriangle(Ray<double>{o, light - o}, p0, p1, p2);
            selfHits += h && h->t < 1.0;
        }
    EXPECT_EQ(selfHits, 0) << "shadow acne: a shadow ray from the hit point itself finds its "
                              "own triangle at t ~ 0; offset its origin (§15.4.8)";
}

// ---------------------------------------------------------------- 15.5 edge functions

TEST(Unit, Task5_EdgeFunctionIsTwiceTheSignedArea) {
    const FixedPoint a{0, 0}, b{256, 0}, below{0, 256}, above{0, -256};
    EXPECT_EQ(edgeFunction(a, b, below), 256 * 256)
        << "a -> b to the right, p below it (y down): clockwise on screen, positive";
    EXPECT_EQ(edgeFunction(a, b, above), -256 * 256);
    EXPECT_EQ(edgeFunction(a, b, FixedPoint{512, 0}), 0) << "on the edge's line: zero";
    EXPECT_EQ(edgeFunction({3, 7}, {1000, -20}, {-300, 900}),
              (1000 - 3) * (900 - 7) - (-20 - 7) * (-300 - 3));
}

TEST(Unit, Task5_TopLeftRule) {
    EXPECT_TRUE(isTopLeft({0, 0}, {256, 0})) << "horizontal, left to right: a top edge";
    EXPECT_FALSE(isTopLeft({256, 0}, {0, 0})) << "horizontal, right to left: a bottom edge";
    EXPECT_TRUE(isTopLeft({0, 256}, {100, 0})) << "going up the screen (y decreasing): left";
    EXPECT_FALSE(isTopLeft({100, 0}, {0, 256})) << "going down the screen: a right edge";
}

// ---------------------------------------------------------------- 15.6 clipping

ClipVertex cv(double x, double y, double z, double w, int k) {
    return {{x, y, z, w}, glm::dvec3(k == 0, k == 1, k == 2)};
}
const glm::dvec4 kNear{0, 0, 1, 1};

TEST(Unit, Task6_TriangleInsideIsKept) {
    const std::vector<ClipVertex> t = {cv(0, 0, 0, 1, 0), cv(1, 0, 0.5, 1, 1), cv(0, 1, 0.2, 2, 2)};
    const auto out = clipToPlane(t, kNear);
    ASSERT_EQ(out.size(), 3u);
    for (size_t i = 0; i < 3; ++i) EXPECT_EQ(out[i].position, t[i].position);
}

TEST(Unit, Task6_OneVertexBeyondTheNearPlaneGivesAQuad) {
    // Vertex 0 has z < -w: in front of the near plane (nearer than near).
    const std::vector<ClipVertex> t = {cv(0, 0, -3, 1, 0), cv(1, 0, 1, 1, 1), cv(0, 1, 1, 1, 2)};
    const auto out = clipToPlane(t, kNear);
    ASSERT_EQ(out.size(), 4u) << "cutting one corner off a triangle leaves four vertices";
    for (const ClipVertex& v : out) {
        EXPECT_GE(v.position.z + v.position.w, -1e-12) << "every vertex on the kept side";
        EXPECT_NEAR(v.weights.x + v.weights.y + v.weights.z, 1.0, 1e-12);
    }
    // The edge 0 -> 1 crosses z + w = 0 where -2 + 2 t... d0 = -2, d1 = 2: at t = 1/2.
    bool found = false;
    for (const ClipVertex& v : out)
        if (std::abs(v.position.x - 0.5) < 1e-12 && std::abs(v.position.y) < 1e-12) {
            found = true;
            EXPECT_NEAR(v.weights.x, 0.5, 1e-12) << "weights are cut at the same parameter";
            EXPECT_NEAR(v.weights.y, 0.5, 1e-12);
        }
    EXPECT_TRUE(found) << "the new vertex on edge 0 -> 1 lies at its midpoint";
}

TEST(Unit, Task6_TwoVerticesBeyondGiveATriangleAndThreeGiveNothing) {
    const std::vector<ClipVertex> two = {cv(0, 0, -3, 1, 0), cv(1, 0, -3, 1, 1), cv(0, 1, 1, 1, 2)};
    EXPECT_EQ(clipToPlane(two, kNear).size(), 3u);
    const std::vector<ClipVertex> three = {cv(0, 0, -3, 1, 0), cv(1, 0, -2, 1, 1),
                                           cv(0, 1, -5, 1, 2)};
    EXPECT_TRUE(clipToPlane(three, kNear).empty());
}

// ---------------------------------------------------------------- 15.7 rasterization

ScreenVertex sv(double x, double y, double depth = 0.5, double invW = 1.0, int k = 0) {
    return {{x, y}, depth, invW, glm::dvec3(k == 0, k == 1, k == 2)};
}

// Which pixel centres the fill rule gives a triangle, computed here from the definition:
// inside if every edge function is positive, or zero on a top or left edge.
std::vector<int> expectedCoverage(std::array<ScreenVertex, 3> t, int w, int h) {
    FixedPoint v[3] = {toFixedPoint(t[0].position), toFixedPoint(t[1].position),
                       toFixedPoint(t[2].position)};
    auto E = [](FixedPoint a, FixedPoint b, FixedPoint p) { // the cross product, expanded
        return (p.x - a.x) * (a.y - b.y) + (p.y - a.y) * (b.x - a.x);
    };
    if (E(v[0], v[1], v[2]) < 0) std::swap(v[1], v[2]);
    auto topLeft = [](FixedPoint a, FixedPoint b) {
        return (a.y == b.y && b.x > a.x) || b.y < a.y;
    };
    std::vector<int> cover(size_t(w * h), 0);
    if (E(v[0], v[1], v[2]) == 0) return cover;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const FixedPoint p{x * 256 + 128, y * 256 + 128};
            bool in = true;
            for (int k = 0; k < 3; ++k) {
                const FixedPoint a = v[(k + 1) % 3], b = v[(k + 2) % 3];
                const int64_t e = E(a, b, p);
                in = in && (e > 0 || (e == 0 && topLeft(a, b)));
            }
            cover[size_t(y * w + x)] = in;
        }
    return cover;
}

const char* loopName(PixelLoop loop) {
    return loop == PixelLoop::EveryPixel ? "every pixel" : "the bounding box";
}

// Both loops of Task 15.7 against the rule.
void expectCoverage(std::array<ScreenVertex, 3> t, int w, int h, const char* what) {
    const std::vector<int> want = expectedCoverage(t, w, h);
    for (PixelLoop loop : {PixelLoop::EveryPixel, PixelLoop::BoundingBox}) {
        FrameBuffers fb(w, h);
        rasterizeTriangle(t, 7, fb, loop);
        int wrong = 0;
        for (size_t i = 0; i < want.size(); ++i)
            wrong += want[i] != (fb.triangle[i] == 7);
        EXPECT_EQ(wrong, 0) << what << ", over " << loopName(loop)
                            << ": pixels covered differently from the rule (pixel centres at "
                               "i + 1/2, edge functions, top-left rule; Task 15.5)";
    }
}

TEST(Unit, Task7_CoversExactlyThePixelCentresInside) {
    expectCoverage({sv(1.3, 2.1), sv(13.7, 4.4), sv(5.2, 14.9)}, 16, 16, "a general triangle");
    expectCoverage({sv(2, 2), sv(10, 2), sv(2, 10)}, 16, 16, "edges through pixel centres");
    expectCoverage({sv(2.5, 2.5), sv(10.5, 2.5), sv(2.5, 10.5)}, 16, 16,
                   "vertices on pixel centres");
}

TEST(Unit, Task7_EitherWindingAndPartlyOffScreen) {
    expectCoverage({sv(5.2, 14.9), sv(13.7, 4.4), sv(1.3, 2.1)}, 16, 16, "the other winding");
    expectCoverage({sv(-20.5, -3.3), sv(30.1, 4.4), sv(5.2, 40.9)}, 16, 16,
                   "a triangle larger than the image");
}

// The same triangles through both loops: the bounding box only leaves out pixel centres that
// the triangle cannot cover, so both give the same buffers. Overlapping, with depths varying
// across each but in ranges apart (so that no rounding decides which is nearer), either
// winding, partly off the image, one too thin to cover a centre and one of zero area.
TEST(Unit, Task7_EveryPixelAndTheBoundingBoxGiveTheSameBuffers) {
    const std::vector<std::array<ScreenVertex, 3>> mesh = {
        {sv(1.3, 2.1, 0.3), sv(27.7, 4.4, 0.4), sv(5.2, 20.9, 0.45)},
        {sv(30.5, 23.5, 0.5), sv(8.1, 3.3, 0.8), sv(3.9, 22.2, 0.65)},    // the other winding
        {sv(-9.5, -6.0, 0.85), sv(40.2, 7.5, 0.9), sv(12.0, 35.0, 0.95)}, // beyond the image
        {sv(20.0, 2.0, 0.1), sv(31.0, 2.0, 0.1), sv(20.0, 13.0, 0.1)},    // an edge on centres
        {sv(6.1, 6.1, 0.0), sv(6.4, 6.2, 0.0), sv(6.2, 6.4, 0.0)},        // no centre inside
        {sv(4.5, 4.5, 0.0), sv(9.5, 9.5, 0.0), sv(14.5, 14.5, 0.0)},      // zero area
    };
    const int w = 32, h = 24;
    FrameBuffers every(w, h), box(w, h);
    for (size_t i = 0; i < mesh.size(); ++i) {
        rasterizeTriangle(mesh[i], int32_t(i), every, PixelLoop::EveryPixel);
        rasterizeTriangle(mesh[i], int32_t(i), box, PixelLoop::BoundingBox);
    }
    int covered = 0, coverDiffers = 0, depthDiffers = 0, firstCover = -1, firstDepth = -1;
    for (int k = 0; k < w * h; ++k) {
        const size_t i = size_t(k);
        covered += box.triangle[i] >= 0;
        if (every.triangle[i] != box.triangle[i]) {
            if (coverDiffers++ == 0) firstCover = k;
        } else if (box.triangle[i] >= 0 && std::abs(every.depth[i] - box.depth[i]) > 1e-5f) {
            if (depthDiffers++ == 0) firstDepth = k;
        }
    }
    EXPECT_GT(covered, 0) << "nothing was drawn";
    const auto at = [&](int k) {
        return "(" + std::to_string(k % w) + ", " + std::to_string(k / w) + ")";
    };
    if (coverDiffers)
        ADD_FAILURE() << "the two loops keep different triangles at " << coverDiffers << " of "
                      << w * h << " pixels, the first at " << at(firstCover) << ": triangle "
                      << every.triangle[size_t(firstCover)] << " over every pixel, "
                      << box.triangle[size_t(firstCover)]
                      << " over the bounding box (-1: none). Check the bounding box's corners "
                         "and clamping, and the edge functions' steps (§15.6.2)";
    if (depthDiffers)
        ADD_FAILURE() << "the two loops cover alike but store different depths at "
                      << depthDiffers << " pixels, the first at " << at(firstDepth) << ": "
                      << every.depth[size_t(firstDepth)] << " over every pixel, "
                      << box.depth[size_t(firstDepth)]
                      << " over the bounding box. In each, a vertex's depth is weighted by the "
                         "edge function of the edge opposite it, over the area (§15.6.4)";
}

TEST(Unit, Task7_NearerFragmentWins) {
    FrameBuffers fb(16, 16);
    const std::array<ScreenVertex, 3> near = {sv(0, 0, 0.2), sv(16, 0, 0.2), sv(0, 16, 0.2)};
    const std::array<ScreenVertex, 3> far = {sv(0, 0, 0.6), sv(16, 0, 0.6), sv(0, 16, 0.6)};
    rasterizeTriangle(far, 1, fb);
    rasterizeTriangle(near, 2, fb);
    EXPECT_EQ(fb.triangle[3 * 16 + 3], 2) << "the nearer triangle, drawn second, must win";
    FrameBuffers fb2(16, 16);
    rasterizeTriangle(near, 2, fb2);
    rasterizeTriangle(far, 1, fb2);
    EXPECT_EQ(fb2.triangle[3 * 16 + 3], 2)
        << "depth test reversed: a farther fragment (larger z / w) replaced a nearer one";
    EXPECT_NEAR(fb2.depth[3 * 16 + 3], 0.2f, 1e-6f) << "the depth buffer keeps the nearest depth";
}

TEST(Unit, Task7_DepthIsInterpolatedAcrossTheTriangle) {
    FrameBuffers fb(16, 16);
    // Depth 0 at x = 0, 1 at x = 16: at pixel centre x + 0.5 the depth is (x + 0.5) / 16.
    rasterizeTriangle({sv(0, -16, 0.0), sv(16, 8, 1.0), sv(0, 32, 0.0)}, 3, fb);
    rasterizeTriangle({sv(0, -16, 0.0), sv(16, -40, 1.0), sv(16, 8, 1.0)}, 3, fb);
    for (int x : {0, 5, 11})
        EXPECT_NEAR(fb.depth[8 * 16 + size_t(x)], (x + 0.5) / 16, 1e-5) << "at x = " << x;
}

// ---------------------------------------------------------------- 15.8 perspective-correct

TEST(Unit, Task8_WeightsAtTheVerticesAreTheVertices) {
    const std::array<ScreenVertex, 3> t = {sv(0, 0, 0, 1.0, 0), sv(10, 0, 0, 0.5, 1),
                                           sv(0, 10, 0, 0.25, 2)};
    const glm::dvec3 w1 = perspectiveCorrectWeights(t, {10, 0});
    EXPECT_NEAR(w1.y, 1.0, 1e-12);
    EXPECT_NEAR(w1.x + w1.z, 0.0, 1e-12);
}

TEST(Unit, Task8_InterpolationIsPerspectiveCorrect) {
    // Screen midpoint of the edge from v0 (w = 1) to v1 (w = 3): the weights there are
    // (1/2 * 1/1, 1/2 * 1/3) normalized = (3/4, 1/4), not (1/2, 1/2).
    const std::array<ScreenVertex, 3> t = {sv(0, 0, 0, 1.0, 0), sv(10, 0, 0, 1.0 / 3, 1),
                                           sv(0, 10, 0, 1.0, 2)};
    const glm::dvec3 w = perspectiveCorrectWeights(t, {5, 0});
    EXPECT_NEAR(w.x, 0.75, 1e-12)
        << "not perspective-correct: screen-space weights were used directly; interpolate "
           "weight/w and 1/w linearly, then divide (§15.6.4)";
    EXPECT_NEAR(w.y, 0.25, 1e-12);
    EXPECT_NEAR(w.z, 0.0, 1e-12);
}

} // namespace
