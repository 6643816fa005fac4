// Helpers shared by lab 26-radiometry's tests: the z-test of an estimate against a closed form,
// with a hint chosen by which way the estimate is off, and independent references written out
// here (Girard's theorem, the Fresnel equations in Snell's angle form).
#pragma once
#include "cg/testing.h"
#include "radiometry.h"
#include <cmath>
#include <gtest/gtest.h>
#include <sstream>
#include <string>

namespace radtest {

// An estimate's mean must lie within this many standard errors of the closed form
// (common/README.md): with fixed seeds each test is deterministic, a correct estimator is this
// far off with probability 6e-7, and the mistakes the tests name are 30 sigma or more off.
constexpr double kZBound = 5.0;

inline std::string describe(const cg::RunningStats& s, double exact) {
    std::ostringstream o;
    o.precision(8);
    o << "estimate " << s.mean() << " +- " << s.standardError() << " W/m^2 (standard error, "
      << s.count() << " samples) against the closed form " << exact
      << " W/m^2: z = " << cg::zScore(s, exact);
    return o.str();
}

// Unbiased, as far as the estimate's own error bars tell; `high` and `low` are the likely
// mistakes when it comes out too bright or too dark.
inline void expectUnbiased(const cg::RunningStats& s, double exact, const std::string& high,
                           const std::string& low) {
    ASSERT_TRUE(std::isfinite(s.mean())) << "the estimate is " << s.mean() << ". " << high;
    const double z = cg::zScore(s, exact);
    EXPECT_LT(std::abs(z), kZBound) << describe(s, exact) << ". " << (z > 0 ? high : low);
}

// Girard's theorem (spherical excess): a spherical triangle's area on the unit sphere is the
// sum of its angles minus pi. The angle at vertex a is between the great circles to b and to c,
// that is between the tangents at a of the two arcs.
inline double girardSolidAngle(glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
    a = glm::normalize(a), b = glm::normalize(b), c = glm::normalize(c);
    const auto angleAt = [](const glm::dvec3& p, const glm::dvec3& q, const glm::dvec3& r) {
        const glm::dvec3 tq = glm::normalize(q - glm::dot(p, q) * p);
        const glm::dvec3 tr = glm::normalize(r - glm::dot(p, r) * p);
        return std::atan2(glm::length(glm::cross(tq, tr)), glm::dot(tq, tr));
    };
    return angleAt(a, b, c) + angleAt(b, c, a) + angleAt(c, a, b) - M_PI;
}

// Fresnel's reflectances in Snell's angle form (the book's equations written with the angles
// themselves rather than their cosines): R_s = sin^2(i - t) / sin^2(i + t) and
// R_p = tan^2(i - t) / tan^2(i + t). Undefined at normal incidence; below the critical angle.
inline rad::Reflectance snellAngleForm(double thetaI, double etaI, double etaT) {
    const double thetaT = std::asin(etaI / etaT * std::sin(thetaI));
    const double s = std::sin(thetaI - thetaT) / std::sin(thetaI + thetaT);
    const double p = std::tan(thetaI - thetaT) / std::tan(thetaI + thetaT);
    return {s * s, p * p};
}

} // namespace radtest
