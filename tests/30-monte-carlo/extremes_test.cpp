// Lab 30-monte-carlo at the edges (handouts/README.md: a pdf near 0 where the integrand is not; heavy
// tails; 1e8 samples in one sum). Each test names the failure it guards against. Expected
// values are closed forms, or quadratures written out here.
#include "monte_carlo.h"
#include "support.h"
#include <cmath>
#include <gtest/gtest.h>
#include <limits>

using namespace mc;
using namespace mctest;

namespace {
// The largest value rng.uniformDouble() returns: 1 - 2^-53.
const double kLastU = std::nextafter(1.0, 0.0);
} // namespace

// ---------------------------------------------------------------- Task 30.1

// Guards against: |b - a| or a swap of the limits. The integral from 1 to 0 of x is -1/2.
TEST(Extremes, Task1_ReversedLimitsChangeTheSign) {
    cg::Rng rng(311);
    expectUnbiased(estimateUniform([](double x) { return x; }, 1, 0, 20000, rng), -0.5,
                   "the integral from b to a is minus that from a to b: the samples are "
                   "(b - a) f(a + (b - a) u), signed (§30.2)");
}

// ---------------------------------------------------------------- Task 30.2

// Guards against: an estimator with infinite variance, whose error bars lie. The integral of
// x^-3/4 over (0, 1] is 4. Uniform samples X^-3/4 have E[X^-3/2] = infinity: their sample
// variance is whatever the smallest X of the run makes it. With p = 0.3 x^-0.7 (k = -0.7,
// X = u^(10/3)) a sample is X^-0.05 / 0.3, whose second moment is the integral of
// x^-1.5 / (0.3 x^-0.7) = (1/0.3) x^-0.8, that is 5 / 0.3 = 50/3: variance 50/3 - 16 = 2/3.
// k must stay below -2/3 for the sample's fourth moment to be finite too, so that 1e5 samples
// measure the variance to 2-3% (8% at worst over 300 seeds); p ~ x^-1/2 would not even give a
// finite variance: the second moment of f / p is then the integral of 2 / x.
TEST(Extremes, Task2_HeavyTailNeedsImportanceSampling) {
    const Integrand spike = [](double x) { return std::pow(x, -0.75); };
    cg::Rng rng(312);
    const cg::RunningStats is = estimateImportance(spike, powerSampler(-0.7), 100000, rng);
    expectUnbiased(is, 4.0, "importance sampling with p(x) = 0.3 x^(-0.7): X = u^(1/0.3) (§30.5)");
    EXPECT_NEAR(is.variance() / (2.0 / 3.0), 1.0, 0.15) << "the variance of X^(-0.05) / 0.3 is 2/3";
    const cg::RunningStats uniform = estimateUniform(spike, 0, 1, 100000, rng);
    EXPECT_GT(uniform.variance(), 30 * is.variance())
        << "the uniform estimator's variance is infinite; from 1e5 samples it measures far "
           "above the importance-sampled one's 2/3";
}

// Guards against: -log(u) / lambda, infinite at u = 0 (which rng.uniformDouble() can return),
// and -log(1 - u) / lambda with 1 - u formed first, which is 0 for every u below 1e-16 and so
// piles those samples onto x = 0. For tiny u, X = -log1p(-u) / lambda = u / lambda (1 + u/2).
TEST(Extremes, Task2_ExponentialAtTheEndsOfU) {
    const char* hint = "X = -log(1 - u) / lambda, computed as -std::log1p(-u) / lambda: finite "
                       "for every u in [0, 1) and accurate for tiny u (§30.4)";
    EXPECT_EQ(sampleExponential(2, 0.0), 0.0) << hint;
    EXPECT_NEAR(sampleExponential(1, 1e-20) / 1e-20, 1.0, 1e-12) << hint;
    EXPECT_NEAR(sampleExponential(4, 3e-17) / (3e-17 / 4), 1.0, 1e-12) << hint;
    // u = 1 - 2^-53: X = 53 ln 2 / lambda
    EXPECT_NEAR(sampleExponential(1, kLastU), 53 * std::log(2.0), 1e-9) << hint;
}

// Guards against: 0 / 0 = NaN from a sample where the density is 0, which poisons the whole
// estimate. Here u is rounded down to a multiple of 1/8 before X = sqrt(u) (p = 2x), so one
// sample in 8 is X = 0, where f = x^2 and p both vanish; such a sample counts 0. The other
// samples are X / 2 for X = sqrt(j / 8): the mean is the sum over j = 1..7 of sqrt(j / 8) / 16.
TEST(Extremes, Task2_ZeroDensitySampleCountsZeroNotNaN) {
    Sampler1D coarse = powerSampler(1);
    coarse.sample = [](double u) { return samplePower(1, std::floor(8 * u) / 8); };
    double want = 0;
    for (int j = 1; j < 8; ++j)
        want += std::sqrt(j / 8.0) / 16;
    cg::Rng rng(313);
    const cg::RunningStats s =
        estimateImportance([](double x) { return x * x; }, coarse, 20000, rng);
    ASSERT_TRUE(std::isfinite(s.mean()))
        << "the estimate is " << s.mean() << ": a sample where p(X) = 0 must count 0, not "
        << "f(X) / p(X) = 0 / 0 (§30.5)";
    expectUnbiased(s, want, "samples with p(X) = 0 count 0");
}

// ---------------------------------------------------------------- Task 30.3

// Guards against: sqrt of a negative number at the rim. At u.x = 1 - 2^-53 the disk radius
// rounds to 1, and cos^2 + sin^2 of the angle can round above 1, so 1 - x^2 - y^2 < 0. Every
// direction must still be a unit vector on the hemisphere, and u = (0, 0) the pole.
TEST(Extremes, Task3_RimAndPoleSamplesStayOnTheHemisphere) {
    for (int j = 0; j < 4096; ++j) {
        const glm::dvec2 u(kLastU, j / 4096.0);
        for (const glm::dvec3& w : {sampleCosineHemisphere(u), sampleUniformHemisphere(u)}) {
            ASSERT_TRUE(std::isfinite(w.x) && std::isfinite(w.y) && std::isfinite(w.z))
                << "u = (1 - 2^-53, " << u.y << ") gave (" << w.x << ", " << w.y << ", " << w.z
                << "): keep the argument of sqrt(1 - x^2 - y^2) at least 0";
            ASSERT_GE(w.z, 0.0);
            ASSERT_NEAR(glm::length(w), 1.0, 1e-12);
        }
    }
    const glm::dvec3 pole = sampleCosineHemisphere({0, 0});
    EXPECT_NEAR(pole.z, 1.0, 1e-15) << "u.x = 0 is the disk's centre: straight up";
}

// ---------------------------------------------------------------- Task 30.4

// Guards against: importance sampling with a density that goes to 0 where the integrand does
// not. f(x) = 1 + x on [0, 1] (integral 3/2) with p = 2x alone: f / p = (1 + x) / (2x), whose
// second moment, the integral of (1 + x)^2 / (2x), diverges at 0. The defensive mixture
// q = 0.25 + 0.75 (2x) never falls below 0.25: the variance of f / q is the integral of
// (1 + x)^2 / q minus 9/4, 0.20644 by the midpoint rule below.
TEST(Extremes, Task4_DefensiveMixtureKeepsVarianceFinite) {
    const Integrand f = [](double x) { return 1 + x; };
    double second = 0;
    const int m = 100000;
    for (int i = 0; i < m; ++i) {
        const double x = (i + 0.5) / m;
        second += (1 + x) * (1 + x) / (0.25 + 1.5 * x) / m;
    }
    cg::Rng rng(314);
    const cg::RunningStats mix =
        estimateMixture(f, powerSampler(0), powerSampler(1), 0.25, 100000, rng);
    const char* hint = "balance-heuristic mixture of 0.25 uniform + 0.75 (p = 2x) (§30.6)";
    expectUnbiased(mix, 1.5, hint);
    EXPECT_NEAR(mix.variance() / (second - 2.25), 1.0, 0.05)
        << "measured variance " << mix.variance() << ", that of f / q " << second - 2.25 << ": "
        << hint;
    const cg::RunningStats alone = estimateImportance(f, powerSampler(1), 100000, rng);
    EXPECT_GT(alone.variance(), 3 * mix.variance())
        << "p = 2x alone has infinite variance here; measured " << alone.variance();
}

// ---------------------------------------------------------------- Task 30.5

// Guards against: a float running sum. 1e8 samples of 0.1f (= 0.100000001490116...) add to
// 1e8 * 0.1f = 10000000.149011612 (exact in double). A float sum stalls at 2^21 = 2097152:
// there float's spacing is 0.25, and 2^21 + 0.1 rounds back to 2^21, so 79% of the samples are
// lost. (In double this sum happens to be exact, as every partial sum k * 0.1f needs at most
// 24 + 27 = 51 bits; Unit.Task5_CompensationRecoversLostDigits is where double alone fails.)
TEST(Extremes, Task5_HundredMillionSamplesDoNotStall) {
    const long n = 100000000;
    const double exact = double(n) * double(0.1f);
    const double sum = sumSamples(n, [](long) { return 0.1f; });
    EXPECT_NEAR(sum / exact, 1.0, 1e-12)
        << "the sum of 1e8 samples of 0.1f is " << sum << ", not " << exact
        << (std::abs(sum - 2097152.0) < 1 ? ": a float running sum stalls at 2^21, where adding "
                                            "0.1 no longer changes it"
                                          : "")
        << ". Accumulate in double, with Neumaier's compensation, so the sum does not stall";
}
