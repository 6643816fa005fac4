// Lab 31-radiosity against a reference no one here wrote: Eigen's LU decomposition with partial
// pivoting solves (I - diag(rho) F) B = E directly, one channel at a time, on the same form
// factors the student's iterations use. Only this file includes Eigen (a reference header the
// rubric refuses in a submission).
#include "box.h"
#include "radiosity.h"
#include "support.h"
#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

using namespace lab31;
using namespace lab31::testing;

namespace {

// B per patch and channel, and the largest relative residual |(I - rho F) B - E| / |E| (the
// maximum norm) over the channels.
std::vector<glm::dvec3> directSolve(const std::vector<Patch>& patches, const FormFactors& f,
                                    double* residual = nullptr) {
    const int n = f.size;
    std::vector<glm::dvec3> b(size_t(n), glm::dvec3(0.0));
    double worst = 0;
    for (int c = 0; c < 3; ++c) {
        Eigen::MatrixXd a = Eigen::MatrixXd::Identity(n, n);
        Eigen::VectorXd e(n);
        for (int i = 0; i < n; ++i) {
            e(i) = patches[size_t(i)].emission[c];
            for (int j = 0; j < n; ++j) a(i, j) -= patches[size_t(i)].reflectance[c] * f(i, j);
        }
        const Eigen::VectorXd x = a.partialPivLu().solve(e);
        worst = std::max(worst, (a * x - e).lpNorm<Eigen::Infinity>() / e.lpNorm<Eigen::Infinity>());
        for (int i = 0; i < n; ++i) b[size_t(i)][c] = x(i);
    }
    if (residual) *residual = worst;
    return b;
}

// The likely mistake, from the evidence: the lamp (rho = 0) must come out at exactly its E.
std::string hintFor(const std::vector<Patch>& patches, const Solution& s) {
    const double ratio = s.radiosity.at(0).x / patches[0].emission.x;
    if (std::abs(ratio - 2) < 1e-3)
        return "the lamp's B is twice its E: emission added twice (B = E + rho F B, E once) "
               "(§31.10)";
    if (std::abs(ratio) < 1e-3)
        return "the lamp's B is 0 though it emits: reflectance applied to the emitter's own "
               "emission (B = E + rho (F B), not rho (E + F B)) (§31.10)";
    return "B_i = E_i + rho_i sum_j F_ij B_j, iterated until the change is within the tolerance: "
           "check the update and the stopping test (§31.10)";
}

// Largest |B - want| over patches and channels, over the largest want.
double relativeDifference(const std::vector<glm::dvec3>& got, const std::vector<glm::dvec3>& want) {
    double num = 0, den = 0;
    for (size_t i = 0; i < want.size(); ++i)
        for (int c = 0; c < 3; ++c) {
            num = std::max(num, std::abs(got.at(i)[c] - want[i][c]));
            den = std::max(den, std::abs(want[i][c]));
        }
    return num / den;
}

void expectMatchesDirectSolve(Solution (*solve)(const std::vector<Patch>&, const FormFactors&,
                                                const SolveOptions&),
                              const char* name) {
    const Box box = cornellBox({3});
    const FormFactors f = formFactorMatrix(box.patches, 3);
    double residual = 0;
    const std::vector<glm::dvec3> want = directSolve(box.patches, f, &residual);
    std::printf("Eigen's direct solve (%d patches): relative residual %.3g\n", f.size, residual);
    ::testing::Test::RecordProperty("eigen_residual", std::to_string(residual));
    ASSERT_LT(residual, 1e-13);
    const Solution s = solve(box.patches, f, {1e-10, 10000});
    ASSERT_EQ(s.radiosity.size(), box.patches.size());
    ASSERT_TRUE(s.converged) << name << " did not converge in 10000 sweeps. " << hintFor(box.patches, s);
    // The stop test bounds the error by rho / (1 - rho) times the last change (below 3e-9 here).
    EXPECT_LT(relativeDifference(s.radiosity, want), 1e-8)
        << name << " differs from Eigen's direct solve by "
        << relativeDifference(s.radiosity, want) << " (relative, largest). " << hintFor(box.patches, s);
}

} // namespace

TEST(Unit, Task4_JacobiMatchesEigen) { expectMatchesDirectSolve(solveJacobi, "Jacobi"); }

TEST(Unit, Task5_GaussSeidelMatchesEigen) {
    expectMatchesDirectSolve(solveGaussSeidel, "Gauss-Seidel");
}

// Guards against: trusting the stopping test as an error bound when rho is near 1. In a closed
// grey box that reflects rho, the error left when a sweep changes B by delta is up to
// rho / (1 - rho) delta: a factor of 999 at rho = 0.999. Both solvers must still converge (the
// sweeps, measured and reported, grow like 1 / (1 - rho)) and land within that bound of the
// direct solve; Gauss-Seidel in fewer sweeps. The form factors take 8 x 8 outer cells: with 3 x 3
// the closed box's rows sum to up to 1.002 (the midpoint rule's error at the seams), and
// 0.999 times that is above 1, a box that makes light: the iteration would diverge.
TEST(Extremes, Task5_ReflectanceNearOne) {
    std::printf("closed grey box, 2 x 2 patches per wall, tolerance 1e-6:\n");
    for (double rho : {0.5, 0.99, 0.999}) {
        const Box box = cornellBox({2, true, rho});
        const FormFactors f = formFactorMatrix(box.patches, 8);
        double residual = 0;
        const std::vector<glm::dvec3> want = directSolve(box.patches, f, &residual);
        const Solution j = solveJacobi(box.patches, f, {1e-6, 200000});
        const Solution g = solveGaussSeidel(box.patches, f, {1e-6, 200000});
        std::printf("  rho = %g: Jacobi %d sweeps, Gauss-Seidel %d; Eigen's residual %.2g\n", rho,
                    j.sweeps, g.sweeps, residual);
        const std::string tag = "rho_" + std::to_string(int(std::lround(rho * 1000)));
        RecordProperty("jacobi_sweeps_" + tag, j.sweeps);
        RecordProperty("gauss_seidel_sweeps_" + tag, g.sweeps);
        for (const auto& [name, s] : {std::pair{"Jacobi", &j}, {"Gauss-Seidel", &g}}) {
            ASSERT_TRUE(s->converged)
                << name << " at rho = " << rho << " did not converge in 200000 sweeps. "
                << hintFor(box.patches, *s);
            // The bound, in the maximum norm: |B - B*| <= q / (1 - q) * last change, q the
            // largest rho_i sum_j F_ij (rho, to the outer integral's error in the row sums).
            double q = 0;
            const std::vector<double> sums = rowSums(f);
            for (int i = 0; i < f.size; ++i) q = std::max(q, box.patches[size_t(i)].reflectance.x * sums[size_t(i)]);
            ASSERT_LT(q, 1.0) << "rho = " << rho << ": rho times a row sum of F is " << q
                              << ", above 1: this box makes light, and no iteration converges; "
                                 "check the closed box's row sums and reciprocity (Task 31.3) "
                                 "(§31.10)";
            double error = 0;
            for (size_t i = 0; i < want.size(); ++i)
                for (int c = 0; c < 3; ++c) error = std::max(error, std::abs(s->radiosity.at(i)[c] - want[i][c]));
            EXPECT_LE(error, 1.01 * q / (1 - q) * s->changes.back() + 1e-9)
                << name << " at rho = " << rho << ": farther from Eigen's direct solve than the "
                << "stopping test allows. " << hintFor(box.patches, *s);
        }
        EXPECT_LT(g.sweeps, j.sweeps)
            << "rho = " << rho << ": Gauss-Seidel should need fewer sweeps than Jacobi; does it "
            << "read stale values (then it is Jacobi)? (§31.10)";
    }
}
