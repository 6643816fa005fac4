// cg::chiSquare and cg::sidakSignificance (cg/chi_square.h), against the chi-square table's
// critical values and counts worked by hand.
#include "cg/chi_square.h"

#include <gtest/gtest.h>

namespace {

// The upper 5% and 1% points of the chi-square distribution (any statistics table): P(X >= x).
TEST(ChiSquare, PValuesMatchTheTable) {
    struct Row { int k; double x, p; };
    for (const Row& r : {Row{1, 3.841, 0.05}, Row{1, 6.635, 0.01}, Row{10, 18.307, 0.05},
                         Row{10, 23.209, 0.01}, Row{50, 67.505, 0.05}}) {
        // k + 1 cells of 100 expected; the statistic put in the first by hand.
        std::vector<double> expected(size_t(r.k) + 1, 100.0), observed = expected;
        // (o - e)^2 / e + (o' - e)^2 / e with o = e + d, o' = e - d: 2 d^2 / 100 = x.
        const double d = std::sqrt(r.x * 100 / 2);
        observed[0] += d;
        observed[1] -= d;
        const cg::ChiSquare c = cg::chiSquare(observed, expected);
        EXPECT_NEAR(c.statistic, r.x, 1e-9);
        EXPECT_EQ(c.degreesOfFreedom, r.k);
        EXPECT_NEAR(c.pValue, r.p, 2e-4) << "k = " << r.k << ", x = " << r.x;
    }
}

TEST(ChiSquare, PoolsCellsExpectedToHoldFewerThanFive) {
    // Expected 2, 2, 2, 10, 1: pooled as (2+2+2), 10, and the thin 1 joins the last pool.
    const cg::ChiSquare c = cg::chiSquare({3, 1, 2, 9, 2}, {2, 2, 2, 10, 1});
    EXPECT_EQ(c.degreesOfFreedom, 1);
    EXPECT_NEAR(c.statistic, 0.0 / 6 + 0.0 / 11, 1e-12); // 6 against 6, 11 against 11
    EXPECT_NEAR(c.pValue, 1.0, 1e-12);
}

TEST(ChiSquare, SidakKeepsTheFamilyWiseRate) {
    EXPECT_NEAR(cg::sidakSignificance(1), 0.01, 1e-15);
    const double each = cg::sidakSignificance(4);
    EXPECT_NEAR(1 - std::pow(1 - each, 4), 0.01, 1e-15);
    EXPECT_LT(each, 0.01 / 4 * 1.01); // a little above Bonferroni's 0.0025
    EXPECT_GT(each, 0.01 / 4);
}

} // namespace
