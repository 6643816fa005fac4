// Lab 27 hidden variants: other exponents, roughnesses, angles and seeds, so that code fitted
// to the visible tests' numbers fails. Self-contained: the grader runs it without this folder.
#include "../support.h"

using namespace brdf;
using namespace brdftest;

namespace {

TEST(Hidden, Task1_OtherAlbedoAndDirections) {
    for (double t : {0.05, 0.7, 1.45}) {
        EXPECT_NEAR(lambertian(0.37, dir(t, 1.9), dir(1.2, 0.3)), 0.37 / kPi, 1e-15)
            << "albedo / pi (§27.5.2)";
        EXPECT_NEAR(cosinePdf(dir(t, 4.0)), std::cos(t) / kPi, 1e-15) << "cos / pi (§27.5.5)";
    }
    expectFits(fitDirections(sampleCosine, cosinePdf, 60000, 9001, 12, 24),
               "cosine-weighted directions (another seed and grid)",
               "radius sqrt(u.x), density cos(theta) / pi (§27.5.5).");
}

TEST(Hidden, Task2_OtherLobes) {
    const double n = 2 / (0.3 * 0.3) - 2;
    const glm::dvec3 wo = dir(radians(70), 2.2);
    expectFits(fitDirections([&](glm::dvec2 u) { return samplePhong(n, wo, u); },
                             [&](const glm::dvec3& wi) { return phongPdf(n, wo, wi); }, 80000, 9002,
                             24, 48),
               "Phong (n = 20.2) at 70 degrees", "the exponent n + 1 in both (§27.5.5).");
    expectFits(fitDirections([&](glm::dvec2 u) { return sampleBlinnPhong(n, wo, u); },
                             [&](const glm::dvec3& wi) { return blinnPhongPdf(n, wo, wi); }, 80000,
                             9003, 24, 48),
               "Blinn-Phong (n = 20.2) at 70 degrees", "1 / (4 wo . h) (§27.5.5).");
    const double b = albedoByQuadrature(
        [&](const glm::dvec3& wi) { return blinnPhong(13, wi, glm::dvec3(0, 0, 1)); });
    EXPECT_NEAR(b, 1, 1e-6) << "Blinn-Phong with n = 13 at normal incidence reflects " << b
                            << ", not all of it (§27.5.3)";
}

TEST(Hidden, Task3_OtherRoughness) {
    const double alpha = 0.3;
    const glm::dvec3 wo = dir(radians(70), 2.2);
    expectFits(fitDirections([&](glm::dvec2 u) { return sampleGgx(alpha, wo, u); },
                             [&](const glm::dvec3& wi) { return ggxPdf(alpha, wo, wi); }, 80000,
                             9004, 24, 48),
               "GGX (alpha 0.3) at 70 degrees", "1 / (4 wo . h) (§27.5.5, §27.8.3).");
    const double m = hemisphereIntegral([&](const glm::dvec3& h) { return ggxD(0.07, h) * h.z; });
    EXPECT_NEAR(m, 1, 1e-6) << "D cos integrates to 1 for alpha 0.07 too (§27.8.3)";
}

TEST(Hidden, Task4_OtherSigma) {
    for (double sigma : {0.15, 0.8}) {
        const double a = albedoByQuadrature(
            [&](const glm::dvec3& wi) { return orenNayar(1, sigma, wi, glm::dvec3(0, 0, 1)); });
        EXPECT_NEAR(a, kPi / (kPi + (kPi / 2 - 2.0 / 3) * sigma), 1e-8) << "pi A (§27.8.4)";
        const glm::dvec3 wo = dir(radians(88), 0.4);
        expectAtMostOne(furnace([&](const glm::dvec3& wi) { return orenNayar(1, sigma, wi, wo); },
                                1 << 16, 9005),
                        "Oren-Nayar at 88 degrees", "Fujii's A and B (§27.8.4).");
    }
}

} // namespace
