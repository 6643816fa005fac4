// Lab 26-radiometry against a reference no one here wrote: the irradiance integral done by
// Boost.Math's adaptive Gauss-Kronrod quadrature, straight from its definition (§26.7.4):
// E = integral over the disk of L cos(theta_receiver) cos(theta_light) / d^2 dA, which for the
// scene's parallel disk is L h^2 / d^4 dA, d^2 = rho^2 + a^2 - 2 a rho cos(phi) + h^2.
// Only this file includes Boost (a reference header the rubric refuses in a submission).
#include "radiometry.h"
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <gtest/gtest.h>

using namespace rad;

namespace {
double quadratureIrradiance(const DiskLight& light, double a) {
    using boost::math::quadrature::gauss_kronrod;
    const double h = light.heightM;
    const auto ring = [&](double rho) {
        const auto integrand = [&](double phi) {
            const double d2 = rho * rho + a * a - 2 * a * rho * std::cos(phi) + h * h;
            return h * h / (d2 * d2) * rho;
        };
        // The integrand is even in phi: twice the integral over [0, pi].
        return 2 * gauss_kronrod<double, 31>::integrate(integrand, 0.0, M_PI, 10, 1e-14);
    };
    return light.radiance * gauss_kronrod<double, 31>::integrate(ring, 0.0, light.radiusM, 10, 1e-14);
}
} // namespace

// The closed form of Task 26.2 within 1e-10 (relative) of the quadrature, which reaches about
// 1e-14 here, from below the centre to far beyond the rim, for small, equal and large lights.
TEST(Unit, Task2_MatchesBoostQuadrature) {
    double largest = 0;
    for (const DiskLight light : {DiskLight{0.1, 1.0, 1.0}, {1.0, 1.0, 3.0}, {4.0, 0.5, 1.0}})
        for (double a : {0.0, 0.3, 0.99, 1.0, 2.5, 8.0}) {
            const double want = quadratureIrradiance(light, a);
            const double got = diskIrradiance(light, a);
            largest = std::max(largest, std::abs(got - want) / want);
            EXPECT_NEAR(got / want, 1.0, 1e-10)
                << "r = " << light.radiusM << " m, h = " << light.heightM << " m, offset " << a
                << " m: quadrature " << want << " W/m^2, closed form " << got
                << ". E = (pi L / 2)(1 - x / y), x = a^2 + h^2 - r^2, y = sqrt(((a - r)^2 + h^2) "
                   "((a + r)^2 + h^2)) (§26.7.4)";
        }
    RecordProperty("largest_relative_difference", std::to_string(largest));
    std::printf("largest relative difference from Boost's quadrature: %.3g\n", largest);
}
