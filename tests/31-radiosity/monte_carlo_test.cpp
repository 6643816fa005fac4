// Lab 31-radiosity against Monte Carlo: the student's radiosity of every patch of the box
// against the patch means of a random walk through the same box (support.h: written here in
// the tests, lab 31's stand-in for lab 32's path tracer on lab 32's box). A z-test per patch and
// channel, from the estimator's own variance.
#include "box.h"
#include "radiosity.h"
#include "support.h"
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

using namespace lab31;
using namespace lab31::testing;

namespace {

// |z| below this for every patch and channel. With about 90 z-scores per box, a correct
// solution fails at one seed with probability under 1e-4 (each |z| > 5 has 6e-7); the
// mistakes the mutants make are 8 sigma or more off at these walks.
constexpr double kZBound = 5.0;

// The worst |z| over patches and channels; prints every patch's.
double worstZ(const Box& box, const std::vector<glm::dvec3>& b, int walks, uint64_t seed,
              std::string& where) {
    double worst = 0;
    std::printf("patch   wall     B (radiosity)                 Monte Carlo mean, z per channel\n");
    for (size_t i = 0; i < box.patches.size(); ++i) {
        cg::Rng rng(seed, i);
        const PatchEstimate e = estimatePatch(box, int(i), walks, rng);
        std::printf("%4zu %-8s", i, wallName(box.walls[i]));
        for (int c = 0; c < 3; ++c) {
            const double se = e.channel[c].standardError();
            const double diff = b.at(i)[c] - e.channel[c].mean();
            // Zero variance: the lamp (rho = 0) is exactly its E.
            const double z = se > 0 ? diff / se : (std::abs(diff) <= 1e-9 * std::abs(b[i][c]) ? 0 : 1e9);
            std::printf("  %8.4f %8.4f %+5.2f", b[i][c], e.channel[c].mean(), z);
            if (std::abs(z) > worst) {
                worst = std::abs(z);
                where = "patch " + std::to_string(i) + " (" + wallName(box.walls[i]) + "), channel " +
                        std::to_string(c) + ": radiosity " + std::to_string(b[i][c]) +
                        ", Monte Carlo " + std::to_string(e.channel[c].mean()) + " +- " +
                        std::to_string(se);
            }
        }
        std::printf("\n");
    }
    return worst;
}

} // namespace

// The Cornell box at 2 x 2 patches per wall, Gauss-Seidel to 1e-9, against 20000 walks a patch.
TEST(Unit, Task5_AgreesWithMonteCarlo) {
    const Box box = cornellBox({2});
    const Solution s =
        solveGaussSeidel(box.patches, formFactorMatrix(box.patches, 4), {1e-9, 10000});
    ASSERT_EQ(s.radiosity.size(), box.patches.size());
    std::string where;
    const double z = worstZ(box, s.radiosity, 20000, seeded(31), where);
    RecordProperty("worst_z", std::to_string(z));
    EXPECT_LT(z, kZBound)
        << "the radiosity disagrees with a Monte Carlo random walk through the same patches: "
        << where << ", |z| = " << z
        << ". Too bright: emission added twice, or F_ji = F_ij without the area ratio; too dark: a "
           "form factor short of its 1 / (2 pi) or 1 / (pi r^2) (§31.10, §31.5)";
}
