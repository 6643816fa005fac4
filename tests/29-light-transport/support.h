// Helpers shared by lab 29-light-transport's tests: the seeds (moved by tools/labs calibrate),
// the tests' own closed forms (written here again, not taken from the student's Task 29.2),
// Monte Carlo estimates through the student's tracer, and their z-tests.
#pragma once
#include "cg/chi_square.h"
#include "cg/testing.h"
#include "light_transport.h"
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <vector>

namespace lttest {

using lt::kPi;

// Every seed of these tests, moved by CG_CALIBRATION_SEED (tools/labs calibrate): the
// instructor's check that the thresholds hold at other seeds too, and catch every mutant there.
inline uint64_t seeded(uint64_t seed) {
    static const uint64_t shift = [] {
        const char* v = std::getenv("CG_CALIBRATION_SEED");
        return v ? std::strtoull(v, nullptr, 10) : 0ull;
    }();
    return seed + 1000003ull * shift;
}

// Means within this many standard errors of the exact value (common/README.md): a correct
// estimator is further off with probability 6e-7; the mistakes the tests name land 10 to
// 1000 standard errors off.
constexpr double kZBound = 5.0;

// The tests' closed form (Task 29.2, derived again here). With m = Le * (1 - capZ) / 2 the mean
// emission over the wall and rho the albedo, bounce k >= 1 adds rho^k m at every point, so
// S_K(y) = Le(y) + m (rho + ... + rho^K) and L(y) = Le(y) + m rho / (1 - rho).
inline double meanEmission(const lt::SphereScene& s) {
    return s.emittedRadiance * (1.0 - s.capZ) / 2.0;
}
inline double wantRadiance(const lt::SphereScene& s, const glm::dvec3& y) {
    const double rho = s.diffuseAlbedo + s.specularAlbedo;
    return lt::emitted(s, y) + meanEmission(s) * rho / (1.0 - rho);
}
inline double wantPartialSum(const lt::SphereScene& s, const glm::dvec3& y, int K) {
    const double rho = s.diffuseAlbedo + s.specularAlbedo;
    const double series = rho == 1.0 ? K : rho * (1.0 - std::pow(rho, K)) / (1.0 - rho);
    return lt::emitted(s, y) + meanEmission(s) * series;
}

// The radiance at the wall point that the ray from the centre along d meets, estimated from
// n paths traced by the student's tracePath and summed by pathRadiance.
inline cg::RunningStats estimateAt(const lt::SphereScene& s, const glm::dvec3& d,
                                   const lt::TraceOptions& o, int n, uint64_t seed) {
    cg::Rng rng(seeded(seed), 29);
    cg::RunningStats stats;
    lt::Path path;
    for (int i = 0; i < n; ++i) {
        lt::tracePath(s, {0, 0, 0}, glm::normalize(d), rng, o, path);
        stats.add(lt::pathRadiance(path));
    }
    return stats;
}

inline std::string describe(const cg::RunningStats& st, double exact) {
    std::ostringstream o;
    o.precision(6);
    o << "estimate " << st.mean() << " +- " << st.standardError() << " (standard error, "
      << st.count() << " paths) against the exact " << exact << ": z = " << cg::zScore(st, exact);
    return o.str();
}

// The estimate is unbiased, as far as its own error bars can tell.
inline void expectUnbiased(const cg::RunningStats& st, double exact, const std::string& hint) {
    ASSERT_TRUE(std::isfinite(st.mean())) << "the estimate is " << st.mean() << ". " << hint;
    if (st.standardError() == 0.0) {
        EXPECT_NEAR(st.mean(), exact, 1e-12 * std::abs(exact) + 1e-300)
            << "every path gave the same radiance. " << hint;
        return;
    }
    EXPECT_LT(std::abs(cg::zScore(st, exact)), kZBound) << describe(st, exact) << ". " << hint;
}

// The lab's chi-square tests together keep a 1% chance of a false alarm: Sidak's correction
// gives each of the kChiSquareTests tests the significance 1 - 0.99^(1/kChiSquareTests).
constexpr int kChiSquareTests = 2; // the scattering events, and one hidden
inline double sidakSignificance() {
    return cg::sidakSignificance(kChiSquareTests);
}

// Scatters n times at the south pole of s with roulette (incoming straight down), and sorts
// the outcomes into cells: 'A', 'S', and 'D' in `slices` slices of z by `sectors` sectors of
// azimuth of the point where the new ray meets the wall. A diffuse bounce from a point of a
// sphere lands uniformly over its area (the kernel is the same for every pair of points), so
// by Archimedes uniformly in z and in the azimuth. Expects the counts to fit the albedos.
inline void expectScatterFits(const lt::SphereScene& s, int n, int slices, int sectors,
                              uint64_t seed, const std::string& hint) {
    const double R = s.radiusM, rhoD = s.diffuseAlbedo, rhoS = s.specularAlbedo;
    const glm::dvec3 y(0, 0, -R), in(0, 0, -1);
    const int cells = slices * sectors;
    std::vector<double> observed(size_t(cells) + 2, 0.0), expected(size_t(cells) + 2, 0.0);
    expected[0] = n * (1 - rhoD - rhoS);
    expected[1] = n * rhoS;
    for (int c = 0; c < cells; ++c)
        expected[size_t(2 + c)] = n * rhoD / cells;
    cg::Rng rng(seeded(seed), 4);
    for (int i = 0; i < n; ++i) {
        const glm::dvec3 u(rng.uniformDouble(), rng.uniformDouble(), rng.uniformDouble());
        const lt::Bounce b = lt::scatter(s, y, in, u, true);
        if (b.event == 'A') {
            observed[0] += 1;
        } else if (b.event == 'S') {
            observed[1] += 1;
        } else {
            ASSERT_EQ(b.event, 'D') << "events are 'D', 'S' or 'A'";
            const glm::dvec3 hit = lt::wallHit(s, y, b.direction) / R;
            const int slice = std::min(slices - 1, int((hit.z + 1) / 2 * slices));
            double phi = std::atan2(hit.y, hit.x);
            if (phi < 0) phi += 2 * kPi;
            const int sector = std::min(sectors - 1, int(phi / (2 * kPi) * sectors));
            observed[size_t(2 + slice * sectors + sector)] += 1;
        }
    }
    const cg::ChiSquare chi = cg::chiSquare(observed, expected);
    EXPECT_GT(chi.pValue, sidakSignificance())
        << "chi-square " << chi.statistic << " with " << chi.degreesOfFreedom
        << " degrees of freedom: p = " << chi.pValue << " < " << sidakSignificance()
        << " (significance 0.01, Sidak-corrected). Absorbed " << observed[0] / n << " (want "
        << 1 - rhoD - rhoS << "), mirror " << observed[1] / n << " (want " << rhoS << "). "
        << hint;
}

// A scene: the sphere of radius R with a cap above capZ R, albedos rho_d and rho_s.
inline lt::SphereScene scene(double capZ, double rhoD, double rhoS = 0.0, double R = 1.0,
                             double Le = 1.0) {
    lt::SphereScene s;
    s.radiusM = R;
    s.capZ = capZ;
    s.diffuseAlbedo = rhoD;
    s.specularAlbedo = rhoS;
    s.emittedRadiance = Le;
    return s;
}

// A unit vector at polar angle theta (from +z) and azimuth phi.
inline glm::dvec3 dir(double theta, double phi) {
    return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

// A path made by hand: its events, nearest the eye first (the last one 'A').
inline lt::Path handPath(const std::string& events, const std::vector<double>& emitted,
                         const std::vector<double>& throughput) {
    lt::Path p;
    p.eye = {0, 0, 0};
    for (size_t i = 0; i < events.size(); ++i) {
        lt::PathVertex v;
        v.point = dir(0.3 + 0.2 * double(i), 1.1 * double(i));
        v.event = events[i];
        v.emitted = emitted[i];
        v.throughput = throughput[i];
        p.vertices.push_back(v);
    }
    return p;
}

} // namespace lttest
