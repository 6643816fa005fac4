// Helpers shared by lab 27-brdfs's tests: directions from angles, integrals over the hemisphere
// by Boost.Math's Gauss-Kronrod quadrature (the reference no one here wrote), the white furnace
// by Monte Carlo with the test's own cosine-weighted directions and a z-test on its own
// variance, and the chi-square test of a direction sampler against the density it claims
// (cg/chi_square.h, as lab 30's tests).
#pragma once
#include "brdfs.h"
#include "cg/chi_square.h"
#include "cg/rng.h"
#include "cg/stats.h"
#include "cg/testing.h"

#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <vector>

namespace brdftest {

constexpr double kPi = 3.14159265358979323846;

// Every seed of these tests, moved by CG_CALIBRATION_SEED (tools/labs calibrate): the
// instructor's check that the thresholds hold at other seeds too, and catch every mutant there.
inline uint64_t seeded(uint64_t seed) {
    static const uint64_t shift = [] {
        const char* v = std::getenv("CG_CALIBRATION_SEED");
        return v ? std::strtoull(v, nullptr, 10) : 0ull;
    }();
    return seed + 1000003ull * shift;
}

// The unit direction at polar angle theta from the normal and azimuth phi.
inline glm::dvec3 dir(double theta, double phi = 0.0) {
    return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}
inline double radians(double degrees) {
    return degrees * kPi / 180;
}

// The integral of g(w) over the hemisphere z > 0, in polar angle and azimuth (dw = sin theta
// dtheta dphi), adaptively in theta (lobes can be narrow) and by 30-point Gauss in phi per
// piece. `thetaMax` narrows the outer range (a lobe about the normal).
inline double hemisphereIntegral(const std::function<double(const glm::dvec3&)>& g,
                                 double thetaMax = kPi / 2) {
    using boost::math::quadrature::gauss;
    using boost::math::quadrature::gauss_kronrod;
    const auto ring = [&](double theta) {
        const double s = std::sin(theta);
        double sum = 0;
        for (int k = 0; k < 8; ++k) // eight pieces of azimuth, 30 points each
            sum += gauss<double, 30>::integrate([&](double phi) { return g(dir(theta, phi)); },
                                                k * kPi / 4, (k + 1) * kPi / 4);
        return sum * s;
    };
    return gauss_kronrod<double, 31>::integrate(ring, 0.0, thetaMax, 12, 1e-11);
}

// The albedo of f seen from wo, the integral of f(wi, wo) cos(theta_i), by quadrature.
inline double albedoByQuadrature(const std::function<double(const glm::dvec3&)>& fOfWi) {
    return hemisphereIntegral([&](const glm::dvec3& wi) { return fOfWi(wi) * wi.z; });
}

// ---------------------------------------------------------------- the white furnace

// The test's own cosine-weighted directions (Malley's method), independent of Task 27.1.
inline glm::dvec3 cosineDirection(cg::Rng& rng) {
    const double u = rng.uniformDouble(), v = rng.uniformDouble();
    const double r = std::sqrt(u), phi = 2 * kPi * v;
    return {r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0, 1 - u))};
}

// The white furnace: the albedo of f from wo (the light reflected when every direction sends
// radiance 1), estimated from n cosine-weighted directions: each sample is f cos / (cos / pi).
inline cg::RunningStats furnace(const std::function<double(const glm::dvec3&)>& fOfWi, int n,
                                uint64_t seed) {
    cg::Rng rng(seeded(seed), 27);
    cg::RunningStats s;
    for (int i = 0; i < n; ++i)
        s.add(kPi * fOfWi(cosineDirection(rng)));
    return s;
}

// The same with directions drawn by a sampler and weighted by its density (for the near-mirror
// extremes, where only the lobe's own sampling finds the lobe).
inline cg::RunningStats furnaceSampled(const std::function<double(const glm::dvec3&)>& fOfWi,
                                       const std::function<glm::dvec3(glm::dvec2)>& draw,
                                       const std::function<double(const glm::dvec3&)>& density,
                                       int n, uint64_t seed) {
    cg::Rng rng(seeded(seed), 28);
    cg::RunningStats s;
    for (int i = 0; i < n; ++i) {
        const glm::dvec3 wi = draw({rng.uniformDouble(), rng.uniformDouble()});
        const double p = density(wi);
        s.add(p > 0 ? fOfWi(wi) * wi.z / p : 0.0);
    }
    return s;
}

// A correct estimate of an albedo at most 1 exceeds 1 by 5 of its standard errors with
// probability 3e-7; a BRDF that reflects 1.5% more than it receives is 30 or more away.
constexpr double kZBound = 5.0;

inline void expectAtMostOne(const cg::RunningStats& s, const std::string& what,
                            const std::string& hint) {
    ASSERT_TRUE(std::isfinite(s.mean())) << what << ": the albedo is " << s.mean() << ". " << hint;
    const double bound = 1 + kZBound * std::max(s.standardError(), 1e-12);
    EXPECT_LE(s.mean(), bound) << what << ": albedo " << s.mean() << " +- " << s.standardError()
                               << " (standard error of " << s.count()
                               << " samples): it reflects more than it receives. " << hint;
}

// ---------------------------------------------------------------- chi-square

// The lab's chi-square tests together keep a 1% chance of a false alarm: Sidak's correction
// gives each of the kChiSquareTests tests the significance 1 - 0.99^(1/kChiSquareTests).
constexpr int kChiSquareTests = 9; // uniform, cosine, Phong, Blinn-Phong, GGX, and four hidden
inline double sidakSignificance() {
    return cg::sidakSignificance(kChiSquareTests);
}

struct Fit {
    cg::ChiSquare chi;
    double below = 0, belowExpected = 0; // samples under the surface, and as the density says
    double hemisphereMass = 0;           // the density's integral over the hemisphere
};

// Draws n directions with draw(u) from a fixed seed into cells of the hemisphere, `rows` equal
// steps of cos(theta) by `columns` equal steps of azimuth (cells of equal solid angle), and one
// cell for every direction below the surface. Each cell's expected count is n times the
// density's integral over it (10 x 10 Gauss points per cell); the cell below expects what the
// density leaves out of the hemisphere. Thin cells are pooled (cg::chiSquare).
inline Fit fitDirections(const std::function<glm::dvec3(glm::dvec2)>& draw,
                         const std::function<double(const glm::dvec3&)>& density, int n,
                         uint64_t seed, int rows = 20, int columns = 40) {
    using boost::math::quadrature::gauss;
    cg::Rng rng(seeded(seed), 3);
    const size_t cells = size_t(rows) * columns;
    std::vector<double> observed(cells + 1, 0.0), expected(cells + 1, 0.0);
    Fit fit;
    for (int i = 0; i < n; ++i) {
        const glm::dvec3 w = draw({rng.uniformDouble(), rng.uniformDouble()});
        if (!(w.z > 0)) { // below, on the surface, or NaN
            observed[0] += 1;
            continue;
        }
        const int r = std::min(rows - 1, int(w.z * rows));
        double phi = std::atan2(w.y, w.x);
        if (phi < 0) phi += 2 * kPi;
        const int c = std::min(columns - 1, int(phi / (2 * kPi) * columns));
        observed[1 + size_t(r) * columns + c] += 1;
    }
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < columns; ++c) {
            const double z0 = double(r) / rows, z1 = double(r + 1) / rows;
            const double p0 = 2 * kPi * c / columns, p1 = 2 * kPi * (c + 1) / columns;
            const double mass = gauss<double, 10>::integrate(
                [&](double z) {
                    const double s = std::sqrt(std::max(0.0, 1 - z * z));
                    return gauss<double, 10>::integrate(
                        [&](double phi) {
                            return density({s * std::cos(phi), s * std::sin(phi), z});
                        },
                        p0, p1);
                },
                z0, z1);
            expected[1 + size_t(r) * columns + c] = n * mass;
            fit.hemisphereMass += mass;
        }
    expected[0] = std::max(0.0, n * (1 - fit.hemisphereMass));
    fit.below = observed[0];
    fit.belowExpected = expected[0];
    fit.chi = cg::chiSquare(observed, expected);
    return fit;
}

// Expects the sampler to fit the density it claims, with the numbers behind the verdict.
inline void expectFits(const Fit& fit, const std::string& what, const std::string& hint) {
    // The likely mistake first: the grader's reason keeps the message's beginning.
    std::ostringstream o;
    o << what << ": the samples do not have the density the pdf claims. ";
    if (fit.hemisphereMass > 1.001)
        o << "The pdf integrates to " << fit.hemisphereMass
          << " over the hemisphere: more than 1 is the density of no sampler. ";
    else if (fit.below > fit.belowExpected + 5 * std::sqrt(fit.belowExpected + 1))
        o << fit.below << " samples fell below the surface where the pdf leaves room for "
          << fit.belowExpected << ". ";
    o << hint << " (chi-square " << fit.chi.statistic << " with " << fit.chi.degreesOfFreedom
      << " degrees of freedom, p = " << fit.chi.pValue << "; the test needs p > "
      << sidakSignificance() << ", significance 0.01 Sidak-corrected for " << kChiSquareTests
      << " tests; " << fit.below << " samples below the surface, " << fit.belowExpected
      << " expected there.)";
    // In the XML report (--gtest_output=xml), for the handout's table of p-values.
    ::testing::Test::RecordProperty("p_value", std::to_string(fit.chi.pValue));
    EXPECT_GT(fit.chi.pValue, sidakSignificance()) << o.str();
}

} // namespace brdftest
