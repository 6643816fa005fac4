// Lab 24-implicits: unit and image tests. Test names carry the task ids of
// handouts/24-implicits.md (Task1_ is Task 24.1). Expected values are the shapes' closed forms
// (areas, volumes, hits), values worked out in the comments, or orders of convergence measured
// from errors against those closed forms; never the solution's output.
#include "support.h"

using namespace implicits;
using namespace imptest;

namespace {

// A set of a cell's segments, for comparing without their order.
std::vector<std::pair<int, int>> sorted(const CellSegments& s) {
    std::vector<std::pair<int, int>> v;
    for (int k = 0; k < s.count && k < 2; ++k)
        v.push_back({s.segments[std::size_t(k)].from, s.segments[std::size_t(k)].to});
    std::sort(v.begin(), v.end());
    return v;
}
std::string str(const std::vector<std::pair<int, int>>& v) {
    std::ostringstream s;
    for (const auto& [a, b] : v)
        s << " " << a << "->" << b;
    return v.empty() ? " none" : s.str();
}

// The three relative errors of a measure at n = 16, 32, 64 cells.
template <typename Measure> std::vector<double> errors(Measure m, double exact) {
    std::vector<double> e;
    for (int n : {16, 32, 64})
        e.push_back(std::fabs(m(n) / exact - 1));
    return e;
}

// Both halvings of h must cut the error by at least 2^1.7: linear interpolation puts each
// vertex within O(h^2) of the surface (§24.6.1); midpoints put it within h / 2.
constexpr double kOrder = 1.7;
void expectSecondOrder(const std::vector<double>& e, const std::string& what) {
    const double p1 = order(e[0], e[1]), p2 = order(e[1], e[2]);
    EXPECT_TRUE(p1 >= kOrder && p2 >= kOrder)
        << what << ": relative errors " << e[0] << ", " << e[1] << ", " << e[2]
        << " at 16, 32, 64 cells converge at order " << p1 << ", then " << p2
        << " (want >= " << kOrder
        << "). An order near 1 or below: vertices not at the zero crossing t = a / "
        << "(a - b) (at the edge's midpoint, say); reread §24.4.1 and §24.6.1";
}

} // namespace

// ---------------------------------------------------------------- Task 24.1: marching squares

TEST(Unit, Task1_EdgeCrossingIsTheZeroOfTheLine) {
    // (0, -1) to (1, 3): zero at 1/4; (0, 2) to (1, -6): at 1/4; a 0 at the far end is the end.
    EXPECT_EQ(edgeCrossing(-1, 3), 0.25) << "t = a / (a - b) (§24.4.1)";
    EXPECT_EQ(edgeCrossing(2, -6), 0.25) << "t = a / (a - b) (§24.4.1)";
    EXPECT_EQ(edgeCrossing(-0.5, 0), 1.0) << "b = 0 is outside: the crossing is at b (t = 1)";
    EXPECT_EQ(edgeCrossing(0, -2), 0.0) << "a = 0 is outside: the crossing is at a (t = 0)";
}

// One corner m inside: the segment cuts it off, from edge m (leaving corner m) back to edge
// m - 1 (entering it), so that the corner is on its left.
TEST(Unit, Task1_OneCornerInOrOut) {
    for (int m = 0; m < 4; ++m) {
        std::array<double, 4> f = {1, 1, 1, 1};
        f[std::size_t(m)] = -1;
        EXPECT_EQ(str(sorted(squareSegments(f, 0.5))), str({{m, (m + 3) % 4}}))
            << "corner " << m << " alone inside: one segment from edge " << m << " to edge "
            << (m + 3) % 4 << ", the inside on its left (§24.2)";
        f = {-1, -1, -1, -1};
        f[std::size_t(m)] = 1;
        EXPECT_EQ(str(sorted(squareSegments(f, -0.5))), str({{(m + 3) % 4, m}}))
            << "corner " << m << " alone outside: one segment from edge " << (m + 3) % 4
            << " to edge " << m << ", the inside on its left: the reverse of the case above";
    }
    EXPECT_EQ(squareSegments({1, 1, 1, 1}, 1).count, 0) << "no corner inside: no segment";
    EXPECT_EQ(squareSegments({-1, -1, -1, -1}, -1).count, 0) << "all inside: no segment";
}

// Corners m and m + 1 inside: entered on edge m - 1, left on edge m + 1.
TEST(Unit, Task1_TwoNeighbouringCornersInside) {
    for (int m = 0; m < 4; ++m) {
        std::array<double, 4> f = {1, 1, 1, 1};
        f[std::size_t(m)] = f[std::size_t((m + 1) % 4)] = -2;
        EXPECT_EQ(str(sorted(squareSegments(f, -0.5))), str({{(m + 1) % 4, (m + 3) % 4}}))
            << "corners " << m << " and " << (m + 1) % 4 << " inside: one segment from edge "
            << (m + 1) % 4 << " to edge " << (m + 3) % 4 << " (§24.2)";
    }
}

// The saddle: corners 0 and 2 inside, 1 and 3 out. Centre inside: the inside is one band, the
// segments cut off corners 1 (edge 0 to edge 1) and 3 (edge 2 to edge 3). Centre outside: the
// inside corners are cut off, 0 (edge 0 to edge 3) and 2 (edge 2 to edge 1).
TEST(Unit, Task1_SaddleDecidedByTheCentre) {
    const std::array<double, 4> f = {-1, 1, -1, 1};
    EXPECT_EQ(str(sorted(squareSegments(f, -0.25))), str({{0, 1}, {2, 3}}))
        << "centre inside: join the inside corners (cut off the outside ones) (§24.4.1)";
    EXPECT_EQ(str(sorted(squareSegments(f, 0.25))), str({{0, 3}, {2, 1}}))
        << "centre outside: cut off each inside corner on its own (§24.4.1)";
    EXPECT_EQ(str(sorted(squareSegments(f, 0.0))), str({{0, 3}, {2, 1}}))
        << "a centre of exactly 0 is outside, as every other value of 0";
    const std::array<double, 4> g = {1, -1, 1, -1};
    EXPECT_EQ(str(sorted(squareSegments(g, -0.25))), str({{1, 2}, {3, 0}}));
    EXPECT_EQ(str(sorted(squareSegments(g, 0.25))), str({{1, 0}, {3, 2}}));
}

// A linear field's contour is a straight line, and linear interpolation finds it exactly: every
// end must be on it, to rounding.
TEST(Unit, Task1_EndsOnTheZeroCrossing) {
    const Field2 line = [](Vec2 p) { return 0.8 * p.x - 0.6 * p.y - 0.137; };
    const std::vector<Segment2> s = marchingSquares(sampleGrid(line, Vec2(-1), 0.25, 8, 8));
    ASSERT_FALSE(s.empty()) << "the line crosses the grid: there must be segments";
    double worst = 0;
    for (const Segment2& x : s)
        worst = std::max({worst, std::fabs(line(x.a)), std::fabs(line(x.b))});
    EXPECT_LT(worst, 1e-14) << "a segment's end is off the line f = 0 by " << worst
                            << ": put it at t = a / (a - b) along its edge, from the edge's "
                               "lower end (§24.4.1)";
}

TEST(Unit, Task1_CircleConvergesAtSecondOrder) {
    const Vec2 c(0.0123, -0.031);
    std::vector<double> eLength, eArea;
    for (int n : {16, 32, 64}) {
        const std::vector<Segment2> s = marchingSquares(
            sampleGrid([&](Vec2 p) { return glm::distance(p, c) - 1; }, Vec2(-1.3), 2.6 / n, n, n));
        ASSERT_EQ(openEnds(s), 0u) << n
                                   << " cells: the contour of a circle must be closed, every "
                                      "end the start of the next segment (§24.2)";
        EXPECT_GT(signedArea(s), 0) << "the contour runs clockwise: the inside must be on the "
                                       "left of each segment";
        eLength.push_back(std::fabs(length(s) / (2 * M_PI) - 1));
        eArea.push_back(std::fabs(signedArea(s) / M_PI - 1));
    }
    expectSecondOrder(eLength, "the circle's length");
    expectSecondOrder(eArea, "the area inside the circle");
}

// ---------------------------------------------------------------- Task 24.2: marching cubes

TEST(Unit, Task2_SphereConvergesAtSecondOrder) {
    expectSecondOrder(
        errors([](int n) { return meshArea(marchingCubes(sphereGrid(n))); }, kSphereArea),
        "the sphere's area");
    expectSecondOrder(
        errors([](int n) { return meshVolume(marchingCubes(sphereGrid(n))); }, kSphereVolume),
        "the sphere's volume");
    const double e = std::fabs(meshArea(marchingCubes(sphereGrid(64))) / kSphereArea - 1);
    EXPECT_LT(e, 1e-3) << "the sphere's area at 64 cells is off by " << e;
}

TEST(Unit, Task2_TorusConvergesAtSecondOrder) {
    expectSecondOrder(
        errors([](int n) { return meshArea(marchingCubes(torusGrid(n))); }, kTorusArea),
        "the torus's area");
    expectSecondOrder(
        errors([](int n) { return meshVolume(marchingCubes(torusGrid(n))); }, kTorusVolume),
        "the torus's volume");
}

// Closed: every edge in exactly two triangles that run it opposite ways; the sphere's Euler
// characteristic V - E + F is 2, the torus's 0; facing outwards, the signed volume is positive.
TEST(Unit, Task2_ClosedAndFacingOutwards) {
    for (const auto& [name, grid, euler] :
         {std::tuple{"sphere", sphereGrid(24), 2L}, std::tuple{"torus", torusGrid(24), 0L}}) {
        const cg::TriMesh m = marchingCubes(grid);
        ASSERT_EQ(cg::meshProblem(m), "") << name;
        EXPECT_EQ(badEdges(m), 0u)
            << name << ": edges not shared by exactly two triangles running them opposite ways. "
            << "Share one vertex per grid edge among the cells around it, and chain the faces' "
            << "segments into loops (§24.6.1)";
        EXPECT_EQ(eulerCharacteristic(m), euler) << name << ": V - E + F";
        EXPECT_GT(meshVolume(m), 0) << name << ": the triangles face inwards (the signed volume "
                                    << "is negative): fan each loop as (p0, pk, pk+1) in the "
                                    << "order the faces' segments run";
    }
}

// One vertex per grid edge the surface crosses, and no other.
TEST(Unit, Task2_OneVertexPerCrossedGridEdge) {
    const Grid3 g = torusGrid(20);
    std::size_t crossed = 0;
    for (int k = 0; k <= g.nz; ++k)
        for (int j = 0; j <= g.ny; ++j)
            for (int i = 0; i <= g.nx; ++i) {
                const bool in = inside(g.at(i, j, k));
                if (i < g.nx && in != inside(g.at(i + 1, j, k))) ++crossed;
                if (j < g.ny && in != inside(g.at(i, j + 1, k))) ++crossed;
                if (k < g.nz && in != inside(g.at(i, j, k + 1))) ++crossed;
            }
    const cg::TriMesh m = marchingCubes(g);
    EXPECT_EQ(m.positions.size(), crossed)
        << "the grid has " << crossed << " crossed edges; one vertex each, shared by the four "
        << "cells around the edge (§24.6.1)";
    const Field3 f = torus();
    double worst = 0;
    for (const Vec3& p : m.positions)
        worst = std::max(worst, std::fabs(f(p)));
    EXPECT_LT(worst, 0.25 * g.spacing * g.spacing / kr)
        << "a vertex is " << worst << " off the surface: the crossing t = a / (a - b)";
}

// A field with many saddle faces: a sphere rippled at the grid's own scale. A face decided by
// anything but its own four values is decided one way by one cell and the other way by its
// neighbour, and the mesh cracks there.
TEST(Unit, Task2_WatertightOnSaddleFaces) {
    const Field3 rippled = [](Vec3 p) {
        return glm::length(p) - 1 +
               0.35 * std::sin(7 * p.x) * std::sin(7 * p.y) * std::sin(7 * p.z);
    };
    const Grid3 g = sampleGrid(rippled, Vec3(-1.6), 0.16, 20, 20, 20);
    // The faces whose corners alternate: the test means something only if there are many.
    int saddles = 0;
    for (int k = 0; k <= g.nz; ++k)
        for (int j = 0; j < g.ny; ++j)
            for (int i = 0; i < g.nx; ++i) {
                const bool a = inside(g.at(i, j, k)), b = inside(g.at(i + 1, j, k)),
                           c = inside(g.at(i + 1, j + 1, k)), d = inside(g.at(i, j + 1, k));
                if (a == c && b == d && a != b) ++saddles;
            }
    ASSERT_GT(saddles, 20) << "the test's field should have saddle faces";
    const cg::TriMesh m = marchingCubes(g);
    const std::size_t bad = badEdges(m);
    EXPECT_EQ(bad, 0u) << bad << " edges are not shared by exactly two triangles: a crack where "
                       << "two cells decided a saddle face differently. Decide each face by "
                       << "the mean of its own four values, never by the cell's (§24.6.1)";
    EXPECT_GT(meshVolume(m), 0);
}

// ---------------------------------------------------------------- Task 24.3: blobby sums

TEST(Unit, Task3_FalloffIsNormalized) {
    for (double R : {0.5, 1.0, 2.0, 3.0}) {
        EXPECT_DOUBLE_EQ(blobFalloff(0, R), 1.0)
            << "radius " << R << ": the falloff must be 1 at the centre whatever the radius: "
            << "(1 - (r / R)^2)^3, not (R^2 - r^2)^3 (not normalized) (§24.5)";
        EXPECT_DOUBLE_EQ(blobFalloff(R / 2, R), 27.0 / 64) << "(1 - 1/4)^3 at half the radius";
        EXPECT_EQ(blobFalloff(R, R), 0.0) << "0 at the radius";
        EXPECT_EQ(blobFalloff(1.5 * R, R), 0.0) << "0 beyond the radius, not (1 - 2.25)^3 < 0";
    }
}

TEST(Unit, Task3_BlobbyFieldIsTheThresholdMinusTheSum) {
    const std::vector<Blob> blobs = {{Vec3(0.0), 1, 1}, {Vec3(1, 0, 0), 2, 0.5}};
    // At (0.5, 0, 0): (1 - 1/4)^3 = 27/64 and 0.5 (1 - 1/16)^3 = 0.5 * 3375/4096.
    EXPECT_NEAR(blobbyField(blobs, 0.7, Vec3(0.5, 0, 0)), 0.7 - 27.0 / 64 - 0.5 * 3375.0 / 4096,
                1e-15)
        << "threshold - sum of weight * falloff (§24.5)";
    EXPECT_EQ(blobbyField(blobs, 0.7, Vec3(10, 0, 0)), 0.7) << "far from every blob: T";
    // One blob's surface is the sphere where (1 - (r/R)^2)^3 = T: r = R sqrt(1 - T^(1/3)).
    const Blob one{kOff, 2, 1};
    const double r = 2 * std::sqrt(1 - std::cbrt(0.3));
    for (const Vec3& d : {Vec3(1, 0, 0), Vec3(0, -1, 0), glm::normalize(Vec3(1, 2, -2))})
        EXPECT_NEAR(blobbyField({one}, 0.3, kOff + r * d), 0.0, 1e-14)
            << "one blob of radius 2 at threshold 0.3 is the sphere of radius " << r;
}

// h = max(k - |a - b|, 0) / k; min(a, b) - h^2 k / 4.
TEST(Unit, Task3_SmoothUnionValues) {
    EXPECT_EQ(smoothUnion(0, 1, 0.5), 0.0) << "|a - b| >= k: the plain min";
    EXPECT_EQ(smoothUnion(0.3, 0.3, 0.5), 0.3 - 0.125) << "a = b: min - k / 4";
    EXPECT_EQ(smoothUnion(0, 0.25, 0.5), -0.03125) << "h = 1/2: min - (1/4)(0.5)/4";
    EXPECT_EQ(smoothUnion(0.25, 0, 0.5), -0.03125) << "symmetric in a and b";
    EXPECT_EQ(smoothUnion(-2, 3, 0), -2.0) << "k = 0: the plain union min(a, b)";
    for (double a : {-1.0, -0.1, 0.0, 0.2})
        for (double b : {-0.3, 0.0, 0.1, 1.0})
            EXPECT_LE(smoothUnion(a, b, 0.4), std::min(a, b)) << "never above the min";
}

// ---------------------------------------------------------------- Task 24.4: normals

TEST(Unit, Task4_GradientOfALinearFieldIsExact) {
    const Field3 f = [](Vec3 p) { return 2 * p.x - 3 * p.y + 0.5 * p.z + 1; };
    const Vec3 g = gradient(f, Vec3(0.3, -0.2, 0.7), 1e-3);
    EXPECT_NEAR(g.x, 2, 1e-9) << "(f(p + h x) - f(p - h x)) / 2h (§24.3)";
    EXPECT_NEAR(g.y, -3, 1e-9) << "(f(p + h y) - f(p - h y)) / 2h (§24.3)";
    EXPECT_NEAR(g.z, 0.5, 1e-9) << "(f(p + h z) - f(p - h z)) / 2h (§24.3)";
}

TEST(Unit, Task4_CentralDifferencesAreSecondOrder) {
    const Field3 f = [](Vec3 p) { return std::sin(p.x) * std::cos(2 * p.y) + p.z * p.z * p.z; };
    const Vec3 p(0.4, 0.3, -0.6);
    const Vec3 exact(std::cos(p.x) * std::cos(2 * p.y), -2 * std::sin(p.x) * std::sin(2 * p.y),
                     3 * p.z * p.z);
    const double e1 = glm::distance(gradient(f, p, 1e-2), exact);
    const double e2 = glm::distance(gradient(f, p, 5e-3), exact);
    EXPECT_GT(order(e1, e2), 1.8) << "errors " << e1 << " and " << e2 << " at h = 1e-2, 5e-3: "
                                  << "a one-sided difference is first order; take f(p + h) - "
                                  << "f(p - h) over 2h (§24.3)";
}

TEST(Unit, Task4_SphereNormalsPointOutward) {
    const Field3 f = sphere();
    for (const Vec3& d : {Vec3(1, 0, 0), Vec3(0, 0, -1), glm::normalize(Vec3(-1, 2, 0.5)),
                          glm::normalize(Vec3(0.3, -0.4, 0.8))}) {
        const Vec3 n = surfaceNormal(f, kOff + d, 1e-5);
        EXPECT_GT(glm::dot(n, d), 0.0)
            << "the normal at " << d.x << ", " << d.y << ", " << d.z << " points inward: the "
            << "gradient is f(p + h) - f(p - h), the way f grows, out of the shape (§24.3)";
        EXPECT_LT(glm::distance(n, d), 1e-8) << "the unit normal of a sphere is (p - c) / r";
    }
}

// ---------------------------------------------------------------- Task 24.5: sphere tracing

// From (0, 0, 3) down the z axis onto the unit sphere: f = 2 at the origin, so the first step
// lands exactly on the surface, where f = 0 is outside; the next step is minStep, inside.
TEST(Unit, Task5_CountsItsStepsExactly) {
    const Field3 f = sphere(Vec3(0.0));
    TraceOptions o;
    o.minStep = 1.0 / 1024;
    const March m = sphereTrace(f, {Vec3(0, 0, 3), Vec3(0, 0, -1)}, o);
    EXPECT_TRUE(m.crossed);
    EXPECT_EQ(m.steps, 2) << "step d / L = 2 to the surface, then minStep into it (§24.9)";
    EXPECT_EQ(m.tBefore, 2.0) << "f = 0 at t = 2 counts as outside";
    EXPECT_EQ(m.tAfter, 2.0 + 1.0 / 1024);
}

// With a true bound L, a step of f / L never passes the surface; only a step of minStep can,
// by minStep at most. A field 3 times a distance has L = 3: stepping f itself jumps 3 times too
// far, into the sphere, and a blob's falloff needs its own L.
TEST(Unit, Task5_NeverOvershootsByMoreThanTheMinStep) {
    const Field3 tripled = [](Vec3 p) { return 3 * (glm::distance(p, kOff) - 1); };
    const double r = std::sqrt(1 - std::cbrt(0.5)); // one blob of radius 1, threshold 1/2
    const Field3 blob = [](Vec3 p) { return blobbyField({{kOff, 1, 1}}, 0.5, p); };
    for (const auto& [name, f, L, radius] : {std::tuple{"3 (|p| - 1)", tripled, 3.0, 1.0},
                                             std::tuple{"a blob", blob, kFalloffSlope, r}}) {
        TraceOptions o;
        o.lipschitz = L;
        o.minStep = 1e-4;
        for (double s : {0.0, 0.3, 0.6, 0.9}) {
            // Aimed at a point inside the sphere, from above it.
            const Vec3 origin = kOff + Vec3(0.5, 0.3, 4), target = kOff + radius * Vec3(s, 0.1, 0);
            const Ray ray{origin, glm::normalize(target - origin)};
            const double exact = sphereHit(ray, kOff, radius);
            ASSERT_TRUE(std::isfinite(exact));
            const March m = sphereTrace(f, ray, o);
            ASSERT_TRUE(m.crossed) << name << ": the ray hits the sphere at t = " << exact
                                   << ", but the march missed it: a step longer than f / L (no "
                                   << "Lipschitz factor) jumps over the surface (§24.9)";
            EXPECT_TRUE(m.tBefore < exact && exact <= m.tAfter && m.tAfter - exact <= o.minStep)
                << name << ", L = " << L << ": the march ended with [" << m.tBefore << ", "
                << m.tAfter << "] but the surface is at " << exact << ". Overshooting by more "
                << "than minStep: the step must be f / L, with the Lipschitz factor (§24.9)";
        }
    }
}

TEST(Unit, Task5_MissesARayThatPassesBy) {
    const Field3 f = sphere();
    TraceOptions o;
    o.tMax = 20;
    const March m = sphereTrace(f, {kOff + Vec3(1.5, 0, 4), Vec3(0, 0, -1)}, o);
    EXPECT_FALSE(m.crossed) << "the ray passes 1.5 from the centre of a unit sphere";
    EXPECT_LE(m.steps, o.maxSteps);
}

// ---------------------------------------------------------------- Task 24.6: refinement

TEST(Unit, Task6_RefinesToTheTolerance) {
    const Field3 f = sphere();
    for (double dx : {0.0, 0.3, 0.6, 0.9}) {
        const Ray ray{kOff + Vec3(dx, 0.1, 3), Vec3(0, 0, -1)};
        const double exact = sphereHit(ray, kOff, 1);
        const double t = refineRoot(f, ray, exact - 0.3, exact + 0.05, 1e-10);
        EXPECT_NEAR(t, exact, 1e-10) << "bisect until the bracket is no wider than the "
                                     << "tolerance, keeping f >= 0 at its low end and f < 0 at "
                                     << "its high end (§24.9)";
    }
}

// On the plane f = 1 - t along the ray, the bracket [0.5, 1.5] has f = 0 exactly at its first
// midpoint, t = 1: outside, so the low end moves there, and the root stays in the bracket.
TEST(Unit, Task6_KeepsTheBracketAndReturnsItsMiddle) {
    const Field3 plane = [](Vec3 p) { return p.z; };
    const Ray down{Vec3(0, 0, 1), Vec3(0, 0, -1)};
    EXPECT_NEAR(refineRoot(plane, down, 0.5, 1.5, 1e-12), 1.0, 1e-12);
    EXPECT_EQ(refineRoot(plane, down, 0.75, 1.25, 1.0), 1.0)
        << "a bracket already narrower than the tolerance: its midpoint";
    EXPECT_EQ(refineRoot(plane, down, 0.5, 1.5, 0.6), 1.25)
        << "[0.5, 1.5] halves once, to [1, 1.5] (f = 0 at t = 1 is outside); 0.5 <= 0.6: "
           "its midpoint 1.25";
}

// ---------------------------------------------------------------- pictures

// The blobby field's contour: marching squares (24.1) on the blobby sum (24.3), so Task 24.3's.
TEST(Images, Task3_Contour) {
    const Scene s = dataScene("blobs.txt");
    cg::testing::expectMatchesReference("contour",
                                        contourPicture(s, 24).render(kContourPixelsPerMm),
                                        "Compare output.png with reference.png: a contour that "
                                        "breaks, or sits off the blue dots' edge: Task 24.1; a "
                                        "different shape: the blobby field (Task 24.3)");
}

TEST(Images, Task2_TorusMesh) {
    const Scene s = dataScene("torus.txt");
    cg::testing::expectMatchesReference(
        "torus_mesh", meshPicture(marchingCubes(s.grid(20)), s, kPictureSize, kPictureSize),
        kMeshHint);
}

TEST(Images, Task3_BlobbyMesh) {
    const Scene s = dataScene("blobs.txt");
    cg::testing::expectMatchesReference(
        "blobs_mesh", meshPicture(marchingCubes(s.grid(24)), s, kPictureSize, kPictureSize),
        kMeshHint);
}

// Sphere tracing (24.5) with the blobs' field (24.3), normals (24.4) and refined hits (24.6):
// Task 24.6's, the last task it needs.
TEST(Images, Task6_TracedBlobs) {
    const Scene s = dataScene("blobs.txt");
    cg::testing::expectMatchesReference(
        "blobs_traced", tracedPicture(s, kPictureSize, kPictureSize).image, kTracedHint);
}
