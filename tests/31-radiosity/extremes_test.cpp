// Lab 31-radiosity at the edges (handouts/README.md: nearly touching patches, reflectance near
// 1), each test naming the failure it guards against. Reflectance near 1 against the direct
// solve is in eigen_reference_test.cpp.
#include "box.h"
#include "radiosity.h"
#include "support.h"
#include <cmath>
#include <gtest/gtest.h>

using namespace lab31;
using namespace lab31::testing;

// Guards against: 0 / 0 at coincident points (r = 0), a NaN that would poison every sum it
// enters. Two cells that share a corner put points there in finer rules than the midpoint's.
TEST(Extremes, Task1_CoincidentPointsGiveZero) {
    const double k = differentialFormFactor({0, 0, 0}, {0, 0, 1}, {0, 0, 0}, {1, 0, 0});
    EXPECT_EQ(k, 0.0) << "got " << k
                      << ": with r = 0 there is no direction between the points; return 0, "
                         "not cos / r with r = 0 (§31.10)";
}

// Guards against: the point-to-point kernel's singularity. Two unit squares 1e-6 m apart
// exchange almost everything (Howell's C-11: F = 1 to within a few 1e-6); the midpoint rule
// on both sides sums kernels of about 1 / (pi 1e-12) and gives nonsense, far above 1. The
// remedy this lab uses: the inner integral in closed form (Task 31.2), bounded by 1 at any
// point; the result is finite and at most 1.
TEST(Extremes, Task2_NearlyTouchingParallelPatches) {
    const Patch floor = floorPatch(0, 1, 0, 1);
    for (double gap : {1e-3, 1e-6, 1e-9}) {
        const double want = howellParallelOpposed(1, 1, gap);
        const double got = formFactor(floor, ceilingPatch(0, 1, 0, 1, gap), 4);
        ASSERT_TRUE(std::isfinite(got)) << "gap " << gap << " m: " << got;
        EXPECT_LE(got, 1.0 + 1e-12) << "gap " << gap << " m: a form factor above 1";
        EXPECT_NEAR(got, want, 2e-3)
            << "gap " << gap << " m: Howell's C-11 gives " << want
            << ": near-touching patches need the inner integral exact (Lambert's contour "
               "integral), not the kernel 1 / (pi r^2) summed at points (§31.10)";
    }
    RecordProperty("quadrature_at_1e-6",
                   std::to_string(formFactorByQuadrature(floor, ceilingPatch(0, 1, 0, 1, 1e-6), 4)));
}

// Guards against: the same singularity at a shared edge, and a wall that almost meets the
// floor (a gap of 1e-9 m below it): the form factor must stay finite and near C-14's.
TEST(Extremes, Task2_NearlyTouchingPerpendicularPatches) {
    const Patch floor = floorPatch(0, 1, 0, 1);
    const double want = howellPerpendicularCommonEdge(1, 1, 1);
    for (double gap : {0.0, 1e-9, 1e-6}) {
        const double got = formFactor(floor, wallPatch(0, 1, gap, 1 + gap), 8);
        ASSERT_TRUE(std::isfinite(got)) << "gap " << gap << " m: " << got;
        EXPECT_NEAR(got, want, 5e-3)
            << "a wall " << gap << " m above the floor's edge: C-14 gives " << want
            << " (§31.10)";
    }
}

// Guards against: normalizing a zero cross product. A point on the line of one of the patch's
// edges (in the patch's plane, outside it) sees the patch edge-on: F = 0, not NaN.
TEST(Extremes, Task2_PointOnAnEdgeLine) {
    const Patch ceiling = ceilingPatch(0, 1, 0, 1, 1);
    const double inPlane = pointToPatchFormFactor({2, 0, 1}, {0, 0, 1}, ceiling);
    ASSERT_TRUE(std::isfinite(inPlane))
        << "a point on the line of an edge: R_k x R_k+1 = 0 there; that edge adds 0 (§31.10)";
    EXPECT_NEAR(inPlane, 0.0, 1e-15) << "a point in the patch's plane sees it edge-on";
}

namespace {
// Each check below runs once per solver, under that solver's task (Jacobi 31.4, Gauss-Seidel
// 31.5), so neither task's points wait on the other's code.

// Guards against: a stopping test that divides by the largest emission. Without any light
// the radiosity is 0 everywhere, reached at once.
void expectNoLightConvergesAtOnce(const char* name, Solver solve) {
    Box box = cornellBox({2});
    box.patches[0].emission = glm::dvec3(0.0);
    const FormFactors f = formFactorMatrix(box.patches, 2);
    const Solution s = solve(box.patches, f, {1e-6, 100});
    EXPECT_TRUE(s.converged) << name << ": no light, nothing to iterate";
    EXPECT_EQ(s.sweeps, 1) << name;
    for (const glm::dvec3& b : s.radiosity) ASSERT_EQ(b, glm::dvec3(0.0)) << name;
}

// Guards against: claiming convergence that was not reached. At rho = 0.999 five sweeps are far
// from enough: converged is false, and five sweeps are made and recorded.
void expectStopsUnconvergedAtMaxSweeps(const char* name, Solver solve) {
    const Box box = cornellBox({2, true, 0.999});
    const FormFactors f = formFactorMatrix(box.patches, 2);
    const Solution s = solve(box.patches, f, {1e-6, 5});
    EXPECT_FALSE(s.converged) << name << " claims convergence after 5 sweeps at rho = 0.999";
    EXPECT_EQ(s.sweeps, 5) << name;
    EXPECT_EQ(s.changes.size(), 5u) << name;
}
} // namespace

TEST(Extremes, Task4_NoLightConvergesAtOnce) {
    expectNoLightConvergesAtOnce("Jacobi", solveJacobi);
}
TEST(Extremes, Task5_NoLightConvergesAtOnce) {
    expectNoLightConvergesAtOnce("Gauss-Seidel", solveGaussSeidel);
}
TEST(Extremes, Task4_StopsUnconvergedAtMaxSweeps) {
    expectStopsUnconvergedAtMaxSweeps("Jacobi", solveJacobi);
}
TEST(Extremes, Task5_StopsUnconvergedAtMaxSweeps) {
    expectStopsUnconvergedAtMaxSweeps("Gauss-Seidel", solveGaussSeidel);
}
