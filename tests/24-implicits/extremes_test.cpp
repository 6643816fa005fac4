// Lab 24-implicits: the edges of the input domain (suite Extremes) and refused input (suite
// BadInput). Each test says the failure it guards against.
#include "support.h"

using namespace implicits;
using namespace imptest;
using cg::testing::expectRefused;

// ---------------------------------------------------------------- values of exactly 0

// Guards against: a lattice value of exactly 0 taken as "on the curve" in one place and as a
// side in another, which opens the contour there (the classic crack). x^2 + y^2 - 1 on a grid of
// spacing 1/2 is exactly 0 at (+-1, 0) and (0, +-1).
TEST(Extremes, Task1_ZeroValuesOnTheLattice) {
    const Grid2 g =
        sampleGrid([](Vec2 p) { return p.x * p.x + p.y * p.y - 1; }, Vec2(-1.5), 0.5, 6, 6);
    ASSERT_EQ(g.at(1, 3), 0.0) << "the test's field is 0 at (-1, 0)";
    const std::vector<Segment2> s = marchingSquares(g);
    for (const Segment2& x : s)
        ASSERT_TRUE(std::isfinite(x.a.x + x.a.y + x.b.x + x.b.y)) << "a NaN point: 0 / 0";
    EXPECT_EQ(openEnds(s), 0u) << "the contour is open where the field is exactly 0: 0 is "
                                  "outside, everywhere (inside() in implicits.h)";
    EXPECT_GT(signedArea(s), 0);
}

// Guards against: the same crack in 3D, and NaN vertices. The cube max(|x|, |y|, |z|) = 1/2 on a
// grid of spacing 1/4 has whole faces of lattice points exactly on it: with 0 outside, the
// inside points are those with every coordinate in {-1/4, 0, 1/4}, each crossing from them ends
// on a lattice point of the cube's surface (t = 1), and the mesh is the convex hull of those
// points: the unit cube with its 12 edges cut off by prisms of volume (1/32)(1/2) and its 8
// corners by the cube [1/4, 1/2]^3 less the tetrahedron x + y + z <= 1, 1/64 - 1/384. Volume
// 1 - 12/64 - 8 (5/384) = 17/24; area: 6 squares of 1/4, 12 strips of (sqrt(2)/4)(1/2) and 8
// triangles of side sqrt(2)/4, 3/2 + 3 sqrt(2)/2 + sqrt(3)/4. Several vertices coincide there,
// so some triangles have zero area.
TEST(Extremes, Task2_ZeroValuesOnTheLatticeDoNotCrack) {
    const Field3 cube = [](Vec3 p) {
        return std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)}) - 0.5;
    };
    const cg::TriMesh m = marchingCubes(sampleGrid(cube, Vec3(-1), 0.25, 8, 8, 8));
    ASSERT_TRUE(finite(m)) << "a vertex is NaN: an edge between two values of 0 was crossed";
    EXPECT_EQ(badEdges(m), 0u) << "the mesh cracks where the field is exactly 0: decide 0 as "
                                  "outside everywhere, in every face of every cell";
    EXPECT_NEAR(meshVolume(m), 17.0 / 24, 1e-12) << "the cut cube's volume";
    EXPECT_NEAR(meshArea(m), 1.5 + 1.5 * std::sqrt(2.0) + std::sqrt(3.0) / 4, 1e-12)
        << "the cut cube's area";
    const cg::TriMesh s = marchingCubes(
        sampleGrid([](Vec3 p) { return glm::dot(p, p) - 1; }, Vec3(-1.5), 0.25, 12, 12, 12));
    EXPECT_TRUE(finite(s));
    EXPECT_EQ(badEdges(s), 0u) << "x^2 + y^2 + z^2 - 1 is 0 at six lattice points";
}

// Guards against: a feature thinner than the grid spacing breaking the mesh. A disc 0.03 thick
// on a grid of spacing 0.1 falls between the lattice points, or is caught at a few of them: the
// pieces found must still be closed. On a grid of spacing 0.01 it is all found.
TEST(Extremes, Task2_ThinPlateBelowTheGridSpacing) {
    const double thick = 0.03, radius = 0.8, z0 = 0.0123;
    const Field3 disc = [&](Vec3 p) {
        return std::max(std::fabs(p.z - z0) - thick / 2, std::hypot(p.x, p.y) - radius);
    };
    const cg::TriMesh coarse =
        marchingCubes(sampleGrid(disc, Vec3(-0.9, -0.9, -0.2), 0.1, 18, 18, 4));
    EXPECT_TRUE(finite(coarse));
    EXPECT_EQ(badEdges(coarse), 0u) << "the pieces of a thin plate found on a coarse grid must "
                                       "still be closed";
    const cg::TriMesh fine =
        marchingCubes(sampleGrid(disc, Vec3(-0.9, -0.9, -0.05), 0.01, 180, 180, 10));
    EXPECT_EQ(badEdges(fine), 0u);
    const double area = 2 * M_PI * radius * radius + 2 * M_PI * radius * thick;
    EXPECT_NEAR(meshArea(fine) / area, 1.0, 0.02)
        << "a plate 3 spacings thick: both faces and the rim, area " << area;
}

// ---------------------------------------------------------------- blobs

// Guards against: NaN or negative values far from a blob, or at its very edge.
TEST(Extremes, Task3_AtAndFarBeyondTheRadius) {
    EXPECT_EQ(blobFalloff(1e300, 1), 0.0);
    EXPECT_EQ(blobFalloff(1, 1e-300), 0.0) << "(r / R)^2 overflows: still 0, not NaN";
    EXPECT_EQ(blobFalloff(std::nextafter(1.0, 2.0), 1), 0.0) << "just past R: 0";
    EXPECT_GE(blobFalloff(std::nextafter(1.0, 0.0), 1), 0.0) << "just inside R: not negative";
    EXPECT_EQ(blobbyField({{Vec3(0.0), 1, -0.5}}, 0.25, Vec3(0.0)), 0.75)
        << "a negative weight carves: T + 0.5 at its centre";
    EXPECT_EQ(blobbyField({}, 0.25, Vec3(0.0)), 0.25) << "no blobs: T everywhere";
}

// ---------------------------------------------------------------- normals

// Guards against: 0 / 0 where the gradient vanishes (the centre of a sphere).
TEST(Extremes, Task4_NoNormalWhereTheGradientVanishes) {
    const Vec3 n = surfaceNormal(sphere(Vec3(0.0)), Vec3(0.0), 1e-3);
    EXPECT_EQ(n, Vec3(0.0)) << "at a centre of symmetry the gradient is 0: return (0, 0, 0), "
                               "not NaN";
}

// ---------------------------------------------------------------- tracing

// Guards against: overshooting when the field grows faster than a distance. 4 (|z| - 0.02), a
// slab 0.04 thick, has Lipschitz bound 4. With L = 1 the first step from z = 1 is 4 times too
// long and lands beyond the slab: the march steps over it. The fix (the handout's): the step
// f / L with the field's true bound, L = 4. The hit is refined by Task 24.6, so this and the
// thin slab are that task's checks.
TEST(Extremes, Task6_LipschitzBoundViolatedIsFixedByTheBound) {
    const Field3 slab = [](Vec3 p) { return 4 * (std::fabs(p.z) - 0.02); };
    const Ray ray{Vec3(0, 0, 1), glm::normalize(Vec3(0.3, 0, -1))};
    const double exact = 0.98 / -ray.direction.z;
    TraceOptions violated;
    violated.tMax = 10;
    const March over = sphereTrace(slab, ray, violated);
    EXPECT_FALSE(over.crossed && over.tAfter - exact < 1e-3)
        << "with L = 1 (violated: the bound is 4) the first step, f(origin) = 3.92, overshoots "
           "the slab; your march found it anyway, so its steps are not max(f / L, minStep)";
    TraceOptions fixed = violated;
    fixed.lipschitz = 4;
    const Hit hit = traceSurface(slab, ray, fixed);
    ASSERT_TRUE(hit.hit) << "with L = 4 the march must find the slab: step f / L, the "
                            "Lipschitz factor (§24.9)";
    EXPECT_NEAR(hit.t, exact, 1e-9);
}

// Guards against: a thin feature stepped over when the minimum step is small enough to see it.
TEST(Extremes, Task6_ThinSlabIsNotSteppedOver) {
    const Field3 slab = [](Vec3 p) { return std::fabs(p.z - 0.0123) - 0.0005; };
    const Ray ray{Vec3(0, 0, 1), glm::normalize(Vec3(3, 0, -1))};
    TraceOptions o;
    o.minStep = 1e-4;
    const Hit hit = traceSurface(slab, ray, o);
    ASSERT_TRUE(hit.hit) << "a slab 1e-3 thick, minStep 1e-4: the march must not step over it";
    EXPECT_NEAR(hit.t, (1 - 0.0123 - 0.0005) / -ray.direction.z, 1e-9);
}

// Guards against: an endless loop on a ray that creeps along a surface without reaching it.
TEST(Extremes, Task5_GrazingRayStopsAfterMaxSteps) {
    const Field3 plane = [](Vec3 p) { return p.z; };
    TraceOptions o;
    o.minStep = 1e-4;
    o.maxSteps = 5000;
    const March m = sphereTrace(plane, {Vec3(0, 0, 1e-4), Vec3(1, 0, 0)}, o);
    EXPECT_FALSE(m.crossed);
    EXPECT_EQ(m.steps, 5000) << "parallel to the plane at 1e-4: steps of 1e-4 until maxSteps";
}

// Guards against: a ray that starts inside, or exactly on the surface, marching off.
TEST(Extremes, Task5_StartsInsideOrOnTheSurface) {
    const Field3 f = sphere(Vec3(0.0));
    const March in = sphereTrace(f, {Vec3(0.2, 0, 0), Vec3(1, 0, 0)}, TraceOptions{});
    EXPECT_TRUE(in.crossed && in.tBefore == 0 && in.tAfter == 0 && in.steps == 0)
        << "f(origin) < 0: crossed at once, tBefore = tAfter = 0, 0 steps";
    TraceOptions o;
    o.tMax = 5;
    const March away = sphereTrace(f, {Vec3(0, 0, 1), Vec3(0, 0, 1)}, o);
    EXPECT_FALSE(away.crossed) << "f = 0 at the origin is outside: marching away finds nothing";
    const March into = sphereTrace(f, {Vec3(0, 0, 1), Vec3(0, 0, -1)}, o);
    EXPECT_TRUE(into.crossed && into.tBefore == 0 && into.tAfter == o.minStep)
        << "from f = 0 inward: one step of minStep into the sphere";
}

// Guards against: a bisection that never ends (a tolerance below the spacing of doubles) or
// that leaves a bracket of zero width.
TEST(Extremes, Task6_TinyToleranceAndZeroWidth) {
    const Field3 f = sphere();
    const Ray ray{kOff + Vec3(0.1, 0.2, 3), Vec3(0, 0, -1)};
    const double exact = sphereHit(ray, kOff, 1);
    EXPECT_NEAR(refineRoot(f, ray, exact - 0.1, exact + 0.1, 1e-300), exact, 1e-14)
        << "stop when no double lies between the ends";
    EXPECT_EQ(refineRoot(f, ray, 2.0, 2.0, 1e-10), 2.0) << "a bracket of zero width";
}

// ---------------------------------------------------------------- refused input

namespace {
Grid2 goodGrid2() {
    return sampleGrid([](Vec2 p) { return glm::length(p) - 1; }, Vec2(-2), 1, 4, 4);
}
Grid3 goodGrid3() {
    return sampleGrid([](Vec3 p) { return glm::length(p) - 1; }, Vec3(-2), 1, 4, 4, 4);
}
} // namespace

TEST(BadInput, Task1_BrokenGridsAreRefused) {
    Grid2 g = goodGrid2();
    g.values.pop_back();
    expectRefused([&] { marchingSquares(g); }, "values", "a grid with a value missing");
    g = goodGrid2();
    g.values[3] = NAN;
    expectRefused([&] { marchingSquares(g); }, "finite", "a NaN value");
    g = goodGrid2();
    g.spacing = 0;
    expectRefused([&] { marchingSquares(g); }, "spacing", "spacing 0");
}

TEST(BadInput, Task2_BrokenGridsAreRefused) {
    Grid3 g = goodGrid3();
    g.nz = 5;
    expectRefused([&] { marchingCubes(g); }, "values", "nz that does not match the values");
    g = goodGrid3();
    g.values[7] = INFINITY;
    expectRefused([&] { marchingCubes(g); }, "finite", "an infinite value");
    g = goodGrid3();
    g.nx = 0;
    expectRefused([&] { marchingCubes(g); }, "cells", "no cells along x");
}

TEST(BadInput, Task3_RadiusAndBlendingAreChecked) {
    expectRefused([] { blobFalloff(0.5, 0); }, "radius", "radius 0");
    expectRefused([] { blobFalloff(0.5, -1); }, "radius", "radius -1");
    expectRefused([] { blobFalloff(0.5, NAN); }, "radius", "radius NaN");
    expectRefused([] { smoothUnion(0, 1, -0.1); }, "k", "k < 0");
    expectRefused([] { smoothUnion(0, 1, NAN); }, "k", "k NaN");
}

TEST(BadInput, Task4_DifferenceStepIsChecked) {
    const Field3 f = sphere();
    expectRefused([&] { gradient(f, Vec3(1, 0, 0), 0); }, "step", "h = 0");
    expectRefused([&] { gradient(f, Vec3(1, 0, 0), -1e-3); }, "step", "h < 0");
    expectRefused([&] { gradient(f, Vec3(1, 0, 0), NAN); }, "step", "h NaN");
}

TEST(BadInput, Task5_OptionsAreChecked) {
    const Field3 f = sphere();
    const Ray ray{Vec3(0, 0, 3), Vec3(0, 0, -1)};
    for (const auto& [why, change] :
         std::vector<std::pair<std::string, std::function<void(TraceOptions&)>>>{
             {"lipschitz 0", [](TraceOptions& o) { o.lipschitz = 0; }},
             {"lipschitz -1", [](TraceOptions& o) { o.lipschitz = -1; }},
             {"lipschitz NaN", [](TraceOptions& o) { o.lipschitz = NAN; }},
             {"minStep 0", [](TraceOptions& o) { o.minStep = 0; }},
             {"minStep NaN", [](TraceOptions& o) { o.minStep = NAN; }},
             {"tMax -1", [](TraceOptions& o) { o.tMax = -1; }},
             {"tMax NaN", [](TraceOptions& o) { o.tMax = NAN; }},
         }) {
        TraceOptions o;
        change(o);
        expectRefused([&] { sphereTrace(f, ray, o); }, why);
    }
}

TEST(BadInput, Task6_BracketIsChecked) {
    const Field3 f = sphere();
    const Ray ray{Vec3(0, 0, 3), Vec3(0, 0, -1)};
    expectRefused([&] { refineRoot(f, ray, 2.5, 1.5, 1e-9); }, "tBefore > tAfter");
    expectRefused([&] { refineRoot(f, ray, 1.5, 2.5, 0); }, "tolerance 0");
    expectRefused([&] { refineRoot(f, ray, NAN, 2.5, 1e-9); }, "tBefore NaN");
    expectRefused([&] { refineRoot(f, ray, 1.5, 2.5, NAN); }, "tolerance NaN");
}
