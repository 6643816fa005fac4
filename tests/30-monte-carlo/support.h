// Helpers shared by lab 30-monte-carlo's tests: samplers built from the student's functions,
// the z-test of an estimate against an exact integral, and the chi-square test of a sampler.
#pragma once
#include "cg/chi_square.h"
#include "cg/testing.h"
#include "monte_carlo.h"
#include <algorithm>
#include <cmath>
#include <functional>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <vector>

namespace mctest {

// Every estimate's mean must lie within this many standard errors of the exact integral
// (common/README.md). With fixed seeds each test is deterministic; a correct estimator is more than
// 5 sigma off with probability 6e-7, while the mistakes the tests name are 30 sigma or more off.
constexpr double kZBound = 5.0;

inline mc::Sampler1D powerSampler(double k) {
    mc::Sampler1D s;
    s.sample = [k](double u) { return mc::samplePower(k, u); };
    s.pdf = [k](double x) { return mc::powerPdf(k, x); };
    return s;
}

inline mc::Sampler1D exponentialSampler(double lambda) {
    mc::Sampler1D s;
    s.sample = [lambda](double u) { return mc::sampleExponential(lambda, u); };
    s.pdf = [lambda](double x) { return mc::exponentialPdf(lambda, x); };
    return s;
}

inline std::string describe(const cg::RunningStats& s, double exact) {
    std::ostringstream o;
    o.precision(6);
    o << "estimate " << s.mean() << " +- " << s.standardError() << " (standard error, " << s.count()
      << " samples) against the exact " << exact << ": z = " << cg::zScore(s, exact);
    return o.str();
}

// The estimate is unbiased, as far as its own error bars can tell.
inline void expectUnbiased(const cg::RunningStats& s, double exact, const std::string& hint) {
    const double z = cg::zScore(s, exact);
    EXPECT_TRUE(std::isfinite(s.mean())) << "the estimate is " << s.mean() << ". " << hint;
    EXPECT_LT(std::abs(z), kZBound) << describe(s, exact) << ". " << hint;
}

// ---------------------------------------------------------------- chi-square goodness of fit

// The lab's chi-square tests together keep a 1% chance of a false alarm: Sidak's correction
// gives each of the kChiSquareTests tests the significance 1 - 0.99^(1/kChiSquareTests).
constexpr int kChiSquareTests = 4; // disk, two hemispheres, and one hidden
inline double sidakSignificance() {
    return cg::sidakSignificance(kChiSquareTests);
}

using cg::ChiSquare;
using cg::chiSquare;

// Draws n points with sample(u) from a fixed seed and sorts each into one of `cells` cells of
// equal probability under the density the sampler claims (cell(point) returns the cell, or -1
// for a point outside every cell, which counts against the fit). Expects the fit to pass.
template <typename Point>
void expectFits(const std::function<Point(glm::dvec2)>& sample,
                const std::function<int(const Point&)>& cell, int cells, int n, uint64_t seed,
                const std::string& hint) {
    cg::Rng rng(seed, 3);
    std::vector<double> observed(size_t(cells) + 1, 0.0), expected(size_t(cells) + 1, 0.0);
    for (int i = 0; i < cells; ++i)
        expected[size_t(i)] = double(n) / cells;
    for (int i = 0; i < n; ++i) {
        const glm::dvec2 u(rng.uniformDouble(), rng.uniformDouble());
        const int c = cell(sample(u));
        observed[size_t(c >= 0 && c < cells ? c : cells)] += 1;
    }
    ASSERT_EQ(observed[size_t(cells)], 0.0)
        << "points fell outside the domain (off the disk or below the horizon). " << hint;
    observed.pop_back();
    expected.pop_back();
    const ChiSquare chi = chiSquare(observed, expected);
    EXPECT_GT(chi.pValue, sidakSignificance())
        << "chi-square " << chi.statistic << " with " << chi.degreesOfFreedom
        << " degrees of freedom: p = " << chi.pValue << " < " << sidakSignificance()
        << " (significance 0.01, Sidak-corrected): the samples do not have the density they "
           "claim. "
        << hint;
}

// The cell of an angle phi = atan2(y, x) among `k` equal sectors.
inline int sector(double y, double x, int k) {
    double phi = std::atan2(y, x);
    if (phi < 0) phi += 2 * M_PI;
    return std::min(k - 1, int(phi / (2 * M_PI) * k));
}

// Cell index of a value v in [0, 1) among m equal bins, or -1 outside.
inline int bin(double v, int m) {
    if (!(v >= 0 && v <= 1)) return -1;
    return std::min(m - 1, int(v * m));
}

} // namespace mctest
