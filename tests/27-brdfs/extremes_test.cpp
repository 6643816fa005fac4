// Lab 27 extremes: grazing angles (cosines near 0), roughness 1e-4 (nearly a mirror) and 1,
// and directions below the surface. Each test names the failure it guards against.
#include "support.h"

using namespace brdf;
using namespace brdftest;

namespace {

const glm::dvec3 kBelow = dir(radians(120), 0.3);              // under the surface
const glm::dvec3 kGrazing = {std::sqrt(1 - 1e-18), 0.0, 1e-9}; // cos(theta) = 1e-9
const glm::dvec3 kGrazingOpposite = {-std::sqrt(1 - 1e-18), 0.0, 1e-9};
const glm::dvec3 kUp = dir(radians(30), 2.0);

// Finite and not negative, the least any BRDF or density owes its caller.
void expectFiniteAndNotNegative(double v, const std::string& what, const std::string& hint) {
    EXPECT_TRUE(std::isfinite(v) && v >= 0) << what << " = " << v << ". " << hint;
}

// Guards against: a negative cosine used as is (negative light, pow of a negative number gives
// NaN) and densities that claim directions the sampler never returns.
TEST(Extremes, Task1_BelowTheSurfaceScattersNothing) {
    const char* hint = "A direction with z <= 0 is under the surface: f = 0 and pdf = 0 there.";
    EXPECT_EQ(lambertian(1, kBelow, kUp), 0.0) << "lambertian(wi below). " << hint;
    EXPECT_EQ(lambertian(1, kUp, kBelow), 0.0) << "lambertian(wo below). " << hint;
    EXPECT_EQ(uniformPdf(kBelow), 0.0) << "uniformPdf(below). " << hint;
    EXPECT_EQ(cosinePdf(kBelow), 0.0) << "cosinePdf(below). " << hint;
}

// Guards against: u at the ends of [0, 1) giving NaN (sqrt of a rounding-negative number) or
// a direction off the unit sphere.
TEST(Extremes, Task1_SamplersAtTheEndsOfTheUnitSquare) {
    const double top = std::nextafter(1.0, 0.0);
    for (glm::dvec2 u :
         {glm::dvec2(0, 0), glm::dvec2(top, top), glm::dvec2(0, top), glm::dvec2(top, 0)})
        for (const glm::dvec3& w : {sampleUniform(u), sampleCosine(u)}) {
            EXPECT_TRUE(std::isfinite(w.x) && std::isfinite(w.y) && std::isfinite(w.z) &&
                        w.z >= 0 && std::abs(glm::length(w) - 1) < 1e-12)
                << "u = (" << u.x << ", " << u.y << ") gave (" << w.x << ", " << w.y << ", " << w.z
                << "): clamp 1 - z^2 at 0 before its square root (§27.5.5)";
        }
}

// Guards against: dividing by a cosine (or by wo . h) that rounds to 0 at grazing angles.
TEST(Extremes, Task2_GrazingAnglesStayFinite) {
    const char* hint = "At grazing angles the cosines are tiny: nothing may divide by them alone.";
    for (const auto& [a, b] : {std::pair{kGrazing, kGrazing}, std::pair{kGrazing, kGrazingOpposite},
                               std::pair{kGrazing, kUp}, std::pair{kUp, kGrazing}})
        for (double n : {0.0, 6.0, 2e8}) {
            expectFiniteAndNotNegative(phong(n, a, b), "phong", hint);
            expectFiniteAndNotNegative(phongPdf(n, b, a), "phongPdf", hint);
            expectFiniteAndNotNegative(blinnPhong(n, a, b), "blinnPhong", hint);
            expectFiniteAndNotNegative(blinnPhongPdf(n, b, a), "blinnPhongPdf", hint);
        }
}

// Guards against: pow of a negative cosine (NaN), and a density or BRDF that is not 0 under
// the surface, so that a renderer weighting by f / pdf divides 0 by 0.
TEST(Extremes, Task2_BelowTheSurfaceScattersNothing) {
    const char* hint = "f = 0 and pdf = 0 for a direction with z <= 0 (wi or wo).";
    for (double n : {0.0, 6.0}) {
        EXPECT_EQ(phong(n, kBelow, kUp), 0.0) << "phong(wi below). " << hint;
        EXPECT_EQ(phong(n, kUp, kBelow), 0.0) << "phong(wo below). " << hint;
        EXPECT_EQ(phongPdf(n, kUp, kBelow), 0.0) << "phongPdf(wi below). " << hint;
        EXPECT_EQ(blinnPhong(n, kBelow, kUp), 0.0) << "blinnPhong(wi below). " << hint;
        EXPECT_EQ(blinnPhongPdf(n, kUp, kBelow), 0.0) << "blinnPhongPdf(wi below). " << hint;
        // A sample under the surface is returned all the same; its density is 0.
        const glm::dvec3 w = samplePhong(n, dir(radians(80)), {0.9, 0.5});
        if (w.z <= 0) {
            EXPECT_EQ(phongPdf(n, dir(radians(80)), w), 0.0)
                << "phongPdf(a sample below). " << hint;
        }
    }
}

// Guards against: roughness 1e-4 (n = 2e8) overflowing the normalization or the lobe's pow,
// and a near-mirror that loses or gains energy. Only the lobe's own sampling finds a lobe this
// narrow, so the furnace here uses it.
TEST(Extremes, Task2_NearMirrorConservesEnergy) {
    const double n = 2 / (1e-4 * 1e-4) - 2;
    for (double degrees : {0.0, 45.0, 85.0}) {
        const glm::dvec3 wo = dir(radians(degrees), 0.2);
        const cg::RunningStats p =
            furnaceSampled([&](const glm::dvec3& wi) { return phong(n, wi, wo); },
                           [&](glm::dvec2 u) { return samplePhong(n, wo, u); },
                           [&](const glm::dvec3& wi) { return phongPdf(n, wo, wi); }, 4096, 700);
        expectAtMostOne(p, "Phong with n = 2e8 at " + std::to_string(int(degrees)) + " degrees",
                        "(n + 2) / (2 pi) cos^n: with n this large, pow(cos, n) underflows "
                        "gracefully; nothing else may overflow (§27.5.3).");
        EXPECT_GT(p.mean(), 0.99 * std::cos(radians(degrees)) - 0.01)
            << "a near-mirror Phong lobe at " << degrees << " degrees reflects " << p.mean()
            << ": the sampler and the density must agree even for a lobe 1e-4 radians wide";
        const cg::RunningStats b = furnaceSampled(
            [&](const glm::dvec3& wi) { return blinnPhong(n, wi, wo); },
            [&](glm::dvec2 u) { return sampleBlinnPhong(n, wo, u); },
            [&](const glm::dvec3& wi) { return blinnPhongPdf(n, wo, wi); }, 4096, 710);
        expectAtMostOne(b,
                        "Blinn-Phong with n = 2e8 at " + std::to_string(int(degrees)) + " degrees",
                        "(n + 2) (n + 4) / (8 pi (2^(-n/2) + n)): 2^(-n/2) underflows to 0, "
                        "and (n + 2) (n + 4) is 4e16, well inside a double (§27.5.3).");
    }
}

// Guards against: alpha^2 tan^2 at grazing (tan -> infinity) giving inf / inf = NaN, and
// 1 / (4 cos_i cos_o) blowing up instead of cancelling against Smith's G1.
TEST(Extremes, Task3_GrazingAnglesStayFinite) {
    const char* hint = "Write D and G1 with cosines (the solution's comments show how): tan^2 "
                       "is infinite at 90 degrees, and G1 ~ 2 cos / alpha there cancels the "
                       "1 / cos of the Cook-Torrance denominator (§27.8.3).";
    for (double alpha : {1e-4, 0.5, 1.0}) {
        expectFiniteAndNotNegative(ggxD(alpha, kGrazing), "ggxD(grazing)", hint);
        expectFiniteAndNotNegative(smithG1(alpha, kGrazing), "smithG1(grazing)", hint);
        for (const auto& [a, b] :
             {std::pair{kGrazing, kGrazing}, std::pair{kGrazing, kUp}, std::pair{kUp, kGrazing},
              std::pair{kGrazing, kGrazingOpposite}}) {
            expectFiniteAndNotNegative(cookTorrance(alpha, 1, a, b), "cookTorrance", hint);
            expectFiniteAndNotNegative(ggxPdf(alpha, b, a), "ggxPdf", hint);
        }
    }
}

// Guards against: a density or BRDF that is not 0 under the surface.
TEST(Extremes, Task3_BelowTheSurfaceScattersNothing) {
    const char* hint = "f = 0, D = 0, G1 = 0 and pdf = 0 for a direction with z <= 0.";
    EXPECT_EQ(ggxD(0.5, kBelow), 0.0) << "ggxD(h below). " << hint;
    EXPECT_EQ(smithG1(0.5, kBelow), 0.0) << "smithG1(below). " << hint;
    EXPECT_EQ(cookTorrance(0.5, 1, kBelow, kUp), 0.0) << "cookTorrance(wi below). " << hint;
    EXPECT_EQ(cookTorrance(0.5, 1, kUp, kBelow), 0.0) << "cookTorrance(wo below). " << hint;
    EXPECT_EQ(ggxPdf(0.5, kUp, kBelow), 0.0) << "ggxPdf(wi below). " << hint;
}

// Guards against: alpha = 1e-4 (D's peak 3e7) and alpha = 1 (D constant, 1 / pi) losing the
// sampler's agreement with its density, or energy.
TEST(Extremes, Task3_RoughnessLimitsConserveEnergy) {
    for (double alpha : {1e-4, 1.0})
        for (double degrees : {0.0, 45.0, 85.0}) {
            const glm::dvec3 wo = dir(radians(degrees), 0.2);
            const cg::RunningStats s = furnaceSampled(
                [&](const glm::dvec3& wi) { return cookTorrance(alpha, 1, wi, wo); },
                [&](glm::dvec2 u) { return sampleGgx(alpha, wo, u); },
                [&](const glm::dvec3& wi) { return ggxPdf(alpha, wo, wi); }, 4096, 720);
            expectAtMostOne(s,
                            "Cook-Torrance (alpha " + std::to_string(alpha) + ") at " +
                                std::to_string(int(degrees)) + " degrees",
                            "D G F / (4 cos_i cos_o) with the density D cos(theta_h) / (4 wo . h) "
                            "(§27.8.3).");
            if (alpha < 0.01) {
                EXPECT_GT(s.mean(), 0.95)
                    << "a near-mirror metal (f0 = 1) at " << degrees << " degrees reflects "
                    << s.mean() << ", not nearly all: D, G or the density is off";
            }
        }
}

// Guards against: t = max(cos) being 0 (both directions grazing, s > 0) and a negative f at
// sigma = 1, where A - B = 0 for directions facing each other.
TEST(Extremes, Task4_GrazingAndRoughnessLimits) {
    const char* hint = "f = albedo (A + B s / t) with s / t at most 1 in size (§27.8.4).";
    for (double sigma : {1e-4, 1.0})
        for (const auto& [a, b] : {std::pair{kGrazing, kGrazing}, std::pair{kGrazing, kUp},
                                   std::pair{kGrazing, kGrazingOpposite}}) {
            expectFiniteAndNotNegative(orenNayar(1, sigma, a, b), "orenNayar", hint);
        }
    EXPECT_EQ(orenNayar(1, 0.5, kBelow, kUp), 0.0) << "below the surface f = 0. " << hint;
    EXPECT_EQ(orenNayar(1, 0.5, kUp, kBelow), 0.0) << "below the surface f = 0. " << hint;
    // sigma 1e-4 is Lambertian to 1e-4.
    EXPECT_NEAR(orenNayar(1, 1e-4, kUp, dir(1.0, 2.5)), 1 / kPi, 1e-4)
        << "sigma -> 0 must give the Lambertian 1 / pi. " << hint;
}

} // namespace
