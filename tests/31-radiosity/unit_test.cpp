// Lab 31-radiosity: Unit tests (each task against Howell's closed forms, sums worked out by hand
// in the comments, and the structure every form factor matrix has) and Images (the pictures
// made through the student's functions against references made by the solution). The direct
// solve by Eigen is in eigen_reference_test.cpp, the Monte Carlo check in monte_carlo_test.cpp,
// the extremes in extremes_test.cpp. Test names carry the task id (Task2_ = Task 31.2).
#include "box.h"
#include "cg/testing.h"
#include "picture.h"
#include "radiosity.h"
#include "support.h"
#include <cmath>
#include <gtest/gtest.h>

using namespace lab31;
using namespace lab31::testing;

// ---------------------------------------------------------------- Task 31.1

// Two points 2 m apart facing each other: cos = cos = 1, so 1 / (4 pi) per m^2. Moved to
// (1, 0, 1) above a point facing up, the other facing down: both cosines 1 / sqrt 2, r^2 = 2,
// (1/2) / (2 pi) = 1 / (4 pi) again.
TEST(Unit, Task1_KernelValues) {
    const char* hint = "the kernel is cos(theta_i) cos(theta_j) / (pi r^2): is the 1 / (pi r^2) "
                       "there, and each cosine from its own normal towards the other point? "
                       "(§31.10)";
    EXPECT_NEAR(differentialFormFactor({0, 0, 0}, {0, 0, 1}, {0, 0, 2}, {0, 0, -1}),
                1 / (4 * M_PI), 1e-15)
        << hint;
    EXPECT_NEAR(differentialFormFactor({0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {0, 0, -1}),
                1 / (4 * M_PI), 1e-15)
        << hint;
    EXPECT_NEAR(differentialFormFactor({0, 0, 0}, {0, 0, 1}, {0, 0, 0.5}, {0, 0, -1}),
                1 / (0.25 * M_PI), 1e-14)
        << "half the distance, four times the kernel. " << hint;
}

// A point behind the other surface, or a surface facing away, exchanges nothing: 0, not a
// negative number (two negative cosines would multiply to a positive one).
TEST(Unit, Task1_KernelIsZeroBehind) {
    const char* hint = "clamp each cosine at 0: a point behind a surface receives nothing from "
                       "it (§31.10)";
    EXPECT_EQ(differentialFormFactor({0, 0, 0}, {0, 0, 1}, {0, 0, 2}, {0, 0, 1}), 0.0) << hint;
    EXPECT_EQ(differentialFormFactor({0, 0, 0}, {0, 0, -1}, {0, 0, 2}, {0, 0, 1}), 0.0)
        << "both facing away: the two negative cosines multiply to a positive number. " << hint;
}

// The midpoint rule on both patches converges to Howell's C-11 (opposed unit squares 1 m apart,
// 0.19982) and to the general parallel case; it errs by O(1 / n^2) for patches apart.
TEST(Unit, Task1_QuadratureMatchesHowell) {
    const char* hint = "F_ij = (1 / A_i) int int kernel dA_j dA_i: the kernel times each cell's "
                       "area on j, averaged over i's cells (§31.10)";
    const Patch floor = floorPatch(0, 1, 0, 1), ceiling = ceilingPatch(0, 1, 0, 1, 1);
    const double want = howellParallelOpposed(1, 1, 1);
    EXPECT_NEAR(want, 0.199825, 1e-6); // the catalogue's own digits: the helper is right
    EXPECT_NEAR(formFactorByQuadrature(floor, ceiling, 8), want, 2e-3) << hint;
    const Patch offset = ceilingPatch(1.5, 2.5, 0.2, 0.9, 1.0);
    EXPECT_NEAR(formFactorByQuadrature(floor, offset, 8),
                howellParallelGeneral(0, 1, 0, 1, 1.5, 2.5, 0.2, 0.9, 1.0), 2e-4)
        << "an offset pair (Howell's general parallel case). " << hint;
}

// ---------------------------------------------------------------- Task 31.2

// Below one corner of a parallel rectangle a x b, c up, Howell's formula; anywhere else, the
// signed sum over the four rectangles the point's foot cuts it into (the formula is odd in a
// and in b).
TEST(Unit, Task2_PointToPatchMatchesHowell) {
    const char* hint = "Lambert's contour integral: F = -(1 / 2 pi) sum gamma_k (u_k . n), gamma_k "
                       "the angle each edge subtends at x (§31.10)";
    const auto corner = [](double a, double b, double c) { return howellPointParallelCorner(a, b, c); };
    EXPECT_NEAR(pointToPatchFormFactor({0, 0, 0}, {0, 0, 1}, ceilingPatch(0, 2, 0, 3, 1.5)),
                corner(2, 3, 1.5), 1e-13)
        << hint;
    const double x0 = 0.3, y0 = -0.4, h = 0.8;
    for (const auto& [x1, x2, y1, y2] :
         {std::tuple{-1.0, 1.0, -1.0, 1.0}, {0.5, 1.7, 0.1, 0.4}, {-2.0, 0.0, -0.3, 3.0}}) {
        const double want = corner(x2 - x0, y2 - y0, h) - corner(x1 - x0, y2 - y0, h) -
                            corner(x2 - x0, y1 - y0, h) + corner(x1 - x0, y1 - y0, h);
        EXPECT_NEAR(pointToPatchFormFactor({x0, y0, 0}, {0, 0, 1}, ceilingPatch(x1, x2, y1, y2, h)),
                    want, 1e-13)
            << "rectangle [" << x1 << ", " << x2 << "] x [" << y1 << ", " << y2 << "]. " << hint;
    }
}

// A point's form factor to a patch that covers its whole view tends to 1; and half a huge
// wall perpendicular to it, to 1/2.
TEST(Unit, Task2_PointToPatchLimits) {
    const char* hint = "Lambert's contour integral: F = -(1 / 2 pi) sum gamma_k (u_k . n) "
                       "(§31.10)";
    EXPECT_NEAR(pointToPatchFormFactor({0, 0, 0}, {0, 0, 1}, ceilingPatch(-1e4, 1e4, -1e4, 1e4, 1)),
                1.0, 1e-4)
        << "a ceiling 10 km wide fills the view: F is 1 to 1e-4. " << hint;
    const Patch wall = wallPatch(-1e4, 1e4, 0, 1e4); // the plane x = 0 above z = 0, facing +x
    EXPECT_NEAR(pointToPatchFormFactor({1e-3, 0, 0}, {0, 0, 1}, wall), 0.5, 1e-4)
        << "a wall rising from the point's foot fills half its view: F = 1/2. " << hint;
}

// With the inner integral exact, 8 x 8 outer cells give Howell's C-11 (the midpoint rule errs by
// about 5e-4 there, O(1 / n^2)), C-14 (the unit cube's neighbouring faces, 0.20004; 16 x 16
// cells, the integrand steep at the shared edge) and the general parallel case.
TEST(Unit, Task2_FormFactorMatchesHowell) {
    const char* hint = "F_ij = average over n x n cell centres of `from` of the point-to-patch "
                       "form factor (§31.10)";
    const double opposed = howellParallelOpposed(1, 1, 1);
    const double adjacent = howellPerpendicularCommonEdge(1, 1, 1);
    EXPECT_NEAR(adjacent, 0.200044, 1e-6);         // the catalogue's digits
    EXPECT_NEAR(opposed + 4 * adjacent, 1.0, 1e-12); // a cube's face sees the other five
    EXPECT_NEAR(formFactor(floorPatch(0, 1, 0, 1), ceilingPatch(0, 1, 0, 1, 1), 8), opposed, 1e-3)
        << hint;
    // The floor [0, 2] x [0, 1] and the wall x = 0 rising 1.5 from its edge along y: C-14 with
    // l = 1 (the shared edge), w = 2 (the floor), h = 1.5 (the wall).
    const Patch floor = floorPatch(0, 2, 0, 1), wall = wallPatch(0, 1, 0, 1.5);
    EXPECT_NEAR(formFactor(floor, wall, 16), howellPerpendicularCommonEdge(1, 2, 1.5), 2e-3)
        << "perpendicular patches sharing an edge (C-14). " << hint;
    EXPECT_NEAR(formFactor(floorPatch(0, 1, 0, 1), ceilingPatch(1.5, 2.5, 0.2, 0.9, 1.0), 8),
                howellParallelGeneral(0, 1, 0, 1, 1.5, 2.5, 0.2, 0.9, 1.0), 1e-4)
        << "an offset parallel pair. " << hint;
}

// ---------------------------------------------------------------- Task 31.3

// In a closed box every patch sees only the box: each row of F sums to 1 (§31.10), up to the
// outer integral's error at the seams.
TEST(Unit, Task3_ClosedBoxRowsSumToOne) {
    const Box box = cornellBox({3, true});
    const FormFactors f = formFactorMatrix(box.patches, 4);
    ASSERT_EQ(f.size, int(box.patches.size()));
    const std::vector<double> sums = rowSums(f);
    int shown = 0;
    for (size_t i = 0; i < sums.size(); ++i)
        if (!(std::abs(sums[i] - 1.0) <= 1e-2) && shown++ < 3)
            ADD_FAILURE() << "patch " << i << " (" << wallName(box.walls[i]) << "): its row sums to "
                          << sums[i] << "; in a closed box every row of F sums to 1 (to 1e-2): a "
                             "row far off means a form factor is missing its 1 / (2 pi) or F_ji "
                             "came from F_ij without the area ratio (§31.10)";
}

// Reciprocity, A_i F_ij = A_j F_ji, for every pair of the box's patches (whose areas differ: the
// ceiling's cells around the lamp are not the walls' squares).
TEST(Unit, Task3_Reciprocity) {
    const Box box = cornellBox({2});
    const FormFactors f = formFactorMatrix(box.patches, 3);
    const int n = f.size;
    int shown = 0;
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) {
            const double ai = box.patches[i].area(), aj = box.patches[j].area();
            const double lhs = ai * f(i, j), rhs = aj * f(j, i);
            if (std::abs(lhs - rhs) > 1e-12 * std::max(std::abs(lhs), 1e-3) && shown++ < 3)
                ADD_FAILURE() << "A_i F_ij = " << lhs << " but A_j F_ji = " << rhs << " (i = " << i
                              << ", j = " << j << ", areas " << ai << " and " << aj
                              << "): reciprocity is broken; F_ji = A_i F_ij / A_j, not F_ij "
                                 "(§31.10)";
        }
}

// Each F_ij (i < j) is Task 31.2's formFactor; F_ii = 0; and F_ji, got by reciprocity, agrees
// with integrating from j to within the outer rule's error.
TEST(Unit, Task3_EntriesAreFormFactors) {
    const Box box = cornellBox({2});
    const FormFactors f = formFactorMatrix(box.patches, 3);
    for (int i = 0; i < f.size; ++i) EXPECT_EQ(f(i, i), 0.0) << "a flat patch does not see itself";
    for (const auto& [i, j] : {std::pair{0, 3}, {2, 9}, {5, 20}, {1, 24}}) {
        EXPECT_NEAR(f(i, j), formFactor(box.patches[i], box.patches[j], 3), 1e-15)
            << "F(" << i << ", " << j << ") should be formFactor(patch " << i << ", patch " << j
            << ", n) (§31.10)";
        EXPECT_NEAR(f(j, i), formFactor(box.patches[j], box.patches[i], 12), 2e-3 * f(j, i) + 1e-4)
            << "F(" << j << ", " << i << ") by reciprocity should be the form factor from patch "
            << j << " to patch " << i << " (§31.10)";
    }
}

// ---------------------------------------------------------------- Tasks 31.4, 31.5 by hand

namespace {
// Three patches with made-up form factors (the solvers need only F, rho and E): patch 0 emits.
struct Toy {
    std::vector<Patch> patches;
    FormFactors f{3};
    Toy() {
        patches.resize(3);
        patches[0].emission = glm::dvec3(10.0);
        patches[0].reflectance = glm::dvec3(0.0);
        patches[1].reflectance = glm::dvec3(0.5);
        patches[2].reflectance = glm::dvec3(0.8);
        const double v[3][3] = {{0, 0.4, 0.6}, {0.3, 0, 0.5}, {0.2, 0.7, 0}};
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) f(i, j) = v[i][j];
    }
};
} // namespace

// From B = E = (10, 0, 0): Jacobi's first sweep is B = E + rho F E = (10, 0.5 * 0.3 * 10,
// 0.8 * 0.2 * 10) = (10, 1.5, 1.6); its second, from those alone: B_1 = 0.5 (0.3 * 10 + 0.5 *
// 1.6) = 1.9, B_2 = 0.8 (0.2 * 10 + 0.7 * 1.5) = 2.44.
TEST(Unit, Task4_JacobiSweepsByHand) {
    const Toy toy;
    const Solution one = solveJacobi(toy.patches, toy.f, {0.0, 1});
    ASSERT_EQ(one.radiosity.size(), 3u);
    const char* hint = "B_i = E_i + rho_i sum_j F_ij B_j with the previous sweep's B_j: emission "
                       "added once, reflectance applied to the gathered light only (§31.10)";
    ASSERT_NEAR(one.radiosity[1].x, 1.5, 1e-14) << hint;
    ASSERT_NEAR(one.radiosity[2].x, 1.6, 1e-14)
        << "after one sweep from B = E, B_2 = 0.8 (0.2 * 10 + 0.7 * 0) = 1.6"
        << (std::abs(one.radiosity[2].x - 2.44) < 1e-9
                ? ": 2.44 means it read this sweep's B_1 = 1.5: Jacobi updated in place (that is "
                  "Gauss-Seidel; write the new B into a second array) (§31.10)"
                : std::string(". ") + hint);
    EXPECT_NEAR(one.radiosity[0].x, 10.0, 1e-14) << hint;
    EXPECT_EQ(one.sweeps, 1);
    EXPECT_FALSE(one.converged);
    ASSERT_EQ(one.changes.size(), 1u) << "one change recorded per sweep";
    EXPECT_NEAR(one.changes[0], 1.6, 1e-14) << "the largest change of the first sweep: 1.6";
    const Solution two = solveJacobi(toy.patches, toy.f, {0.0, 2});
    EXPECT_NEAR(two.radiosity[1].y, 1.9, 1e-14)
        << "the second sweep reads only the first sweep's values. " << hint;
    EXPECT_NEAR(two.radiosity[2].z, 2.44, 1e-14)
        << "the second sweep reads only the first sweep's values: Jacobi updated in place is "
           "Gauss-Seidel (§31.10)";
}

// Gauss-Seidel's first sweep, in order: B_1 = 0.5 (0.3 * 10) = 1.5, then B_2 reads that fresh
// B_1: 0.8 (0.2 * 10 + 0.7 * 1.5) = 2.44 (Jacobi's first sweep has 1.6 there).
TEST(Unit, Task5_GaussSeidelSweepByHand) {
    const Toy toy;
    const Solution one = solveGaussSeidel(toy.patches, toy.f, {0.0, 1});
    ASSERT_EQ(one.radiosity.size(), 3u);
    EXPECT_EQ(one.sweeps, 1);
    ASSERT_EQ(one.changes.size(), 1u) << "one change recorded per sweep";
    EXPECT_NEAR(one.radiosity[1].x, 1.5, 1e-14)
        << "B_i = E_i + rho_i sum_j F_ij B_j: emission once, reflectance on the gathered light "
           "(§31.10)";
    EXPECT_NEAR(one.radiosity[2].x, 2.44, 1e-14)
        << "got " << one.radiosity[2].x << ": B_2 must read the B_1 updated earlier in the same "
        << "sweep (1.6 means stale values, that is Jacobi) (§31.10)";
}

namespace {
// A solver stops at the first sweep whose largest change is within tolerance * max E, and not
// before. Each solver has its own test, under its own task, so neither task's points wait on
// the other's code.
void expectStopsAtTheTolerance(const char* name, Solver solve) {
    const Box box = cornellBox({2});
    const FormFactors f = formFactorMatrix(box.patches, 2);
    const double scale = box.patches[0].emission.x; // the lamp's red, the largest E
    const Solution s = solve(box.patches, f, {1e-6, 1000});
    ASSERT_TRUE(s.converged) << name;
    ASSERT_EQ(int(s.changes.size()), s.sweeps) << name << ": one change per sweep";
    EXPECT_LE(s.changes.back(), 1e-6 * scale) << name;
    if (s.sweeps > 1) {
        EXPECT_GT(s.changes[s.sweeps - 2], 1e-6 * scale)
            << name << ": stop at the first sweep within the tolerance, not later";
    }
}
} // namespace

TEST(Unit, Task4_StopsAtTheTolerance) { expectStopsAtTheTolerance("Jacobi", solveJacobi); }
TEST(Unit, Task5_StopsAtTheTolerance) { expectStopsAtTheTolerance("Gauss-Seidel", solveGaussSeidel); }

// Gauss-Seidel needs fewer sweeps than Jacobi on the box (its matrix is nonnegative and its
// Jacobi iteration converges: the Stein-Rosenberg theorem), about half here.
TEST(Unit, Task5_FewerSweepsThanJacobi) {
    const Box box = cornellBox({3});
    const FormFactors f = formFactorMatrix(box.patches, 3);
    const Solution j = solveJacobi(box.patches, f, {1e-9, 10000});
    const Solution g = solveGaussSeidel(box.patches, f, {1e-9, 10000});
    RecordProperty("jacobi_sweeps", j.sweeps);
    RecordProperty("gauss_seidel_sweeps", g.sweeps);
    EXPECT_LT(g.sweeps, j.sweeps)
        << "Gauss-Seidel took " << g.sweeps << " sweeps, Jacobi " << j.sweeps
        << ": reading the values already updated in this sweep should save sweeps; does "
           "solveGaussSeidel read stale values (then it is Jacobi)? (§31.10)";
}

// ---------------------------------------------------------------- Images

namespace {
constexpr int kPictureSize = 64;
Solution boxSolution(const Box& box) {
    return solveGaussSeidel(box.patches, formFactorMatrix(box.patches, 3), {1e-7, 10000});
}
} // namespace

TEST(Images, Task2_LampView) {
    const Box box = cornellBox({3});
    cg::testing::expectMatchesReference(
        "lamp", renderLampView(box, kPictureSize, kPictureSize),
        "the form factor from each visible point to the lamp: brightest below it, falling off "
        "with distance and with the angle to the lamp; all dark: the sign of the contour "
        "integral (§31.10)");
}

TEST(Images, Task5_Box) {
    const Box box = cornellBox({3});
    cg::testing::expectMatchesReference(
        "box", renderBox(box, boxSolution(box).radiosity, kPictureSize, kPictureSize),
        "the box, flat-shaded: too bright all over, emission added more than once or F_ji = F_ij; "
        "walls black, the lamp's light never gathered; colours bleeding too little, the "
        "iteration stopped early (§31.10)");
}
