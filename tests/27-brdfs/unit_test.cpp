// Lab 27 unit tests: each model's values against formulas written here another way, its
// normalization by quadrature, the white furnace (albedo at most 1 at every incident angle),
// reciprocity, and each sampler against its own density by chi-square.
#include "support.h"

using namespace brdf;
using namespace brdftest;

namespace {

constexpr int kFurnaceSamples = 1 << 17;
constexpr int kFitSamples = 100000;
const double kAngles[] = {0.0, 30.0, 60.0, 80.0, 89.0, 89.9};

// Random pairs of directions above the surface, the same for every test.
std::vector<std::pair<glm::dvec3, glm::dvec3>> pairsAbove(int n, uint64_t seed) {
    cg::Rng rng(seed, 5);
    std::vector<std::pair<glm::dvec3, glm::dvec3>> out;
    for (int i = 0; i < n; ++i) {
        const glm::dvec3 a = dir(std::acos(rng.uniformDouble()), 2 * kPi * rng.uniformDouble());
        const glm::dvec3 b = dir(std::acos(rng.uniformDouble()), 2 * kPi * rng.uniformDouble());
        out.emplace_back(a, b);
    }
    return out;
}

void expectReciprocal(const std::function<double(const glm::dvec3&, const glm::dvec3&)>& f,
                      const std::string& what, const std::string& hint) {
    for (const auto& [a, b] : pairsAbove(200, 11)) {
        const double ab = f(a, b), ba = f(b, a);
        ASSERT_NEAR(ab, ba, 1e-12 * std::max(1.0, std::abs(ab)))
            << what << " is not reciprocal: f(wi, wo) = " << ab << " but f(wo, wi) = " << ba
            << " for wi = (" << a.x << ", " << a.y << ", " << a.z << "), wo = (" << b.x << ", "
            << b.y << ", " << b.z << ") (Helmholtz reciprocity, §27.3.3). " << hint;
    }
}

// ---------------------------------------------------------------- Task 27.1

TEST(Unit, Task1_LambertianIsAlbedoOverPi) {
    for (double albedo : {1.0, 0.5, 0.18})
        for (const auto& [wi, wo] : pairsAbove(20, 1))
            ASSERT_NEAR(lambertian(albedo, wi, wo), albedo / kPi, 1e-15)
                << "the Lambertian BRDF is albedo / pi for every pair of directions above the "
                   "surface: a BRDF of albedo alone (without the 1/pi) reflects pi times the light "
                   "it receives (§27.5.2)";
}

TEST(Unit, Task1_DensitiesHaveTheirValues) {
    for (double theta : {0.0, 0.3, 1.0, 1.5}) {
        const glm::dvec3 w = dir(theta, 0.7);
        EXPECT_NEAR(uniformPdf(w), 1 / (2 * kPi), 1e-15)
            << "uniform directions on the hemisphere have density 1 / (2 pi) (§27.5.5)";
        EXPECT_NEAR(cosinePdf(w), std::cos(theta) / kPi, 1e-15)
            << "cosine-weighted directions have density cos(theta) / pi (§27.5.5)";
    }
}

TEST(Unit, Task1_DirectionsAreUnitLength) {
    for (int i = 0; i < 16; ++i)
        for (int j = 0; j < 16; ++j) {
            const glm::dvec2 u((i + 0.5) / 16, (j + 0.5) / 16);
            EXPECT_NEAR(glm::length(sampleUniform(u)), 1, 1e-12)
                << "sampleUniform's directions must be unit vectors: z = u.x and the rest "
                   "sqrt(1 - z^2) (§27.5.5)";
            EXPECT_NEAR(glm::length(sampleCosine(u)), 1, 1e-12)
                << "sampleCosine's directions must be unit vectors: the disk's point at radius "
                   "sqrt(u.x), lifted by z = sqrt(1 - r^2) (§27.5.5)";
        }
}

TEST(Unit, Task1_UniformSamplesFitTheirDensity) {
    expectFits(fitDirections(sampleUniform, uniformPdf, kFitSamples, 101), "uniform directions",
               "Uniform on the hemisphere is z = u.x (not 2 u.x - 1, which fills the whole sphere "
               "and puts half the samples below the surface) and phi = 2 pi u.y (§27.5.5).");
}

TEST(Unit, Task1_CosineSamplesFitTheirDensity) {
    expectFits(fitDirections(sampleCosine, cosinePdf, kFitSamples, 102),
               "cosine-weighted directions",
               "The disk's point needs radius sqrt(u.x): radius u.x crowds the samples about the "
               "normal. The density is cos(theta) / pi (§27.5.5).");
}

TEST(Unit, Task1_DensitiesIntegrateToOne) {
    EXPECT_NEAR(hemisphereIntegral(uniformPdf), 1, 1e-9)
        << "uniformPdf must integrate to 1 over the hemisphere: 1 / (2 pi) (§27.5.5)";
    EXPECT_NEAR(hemisphereIntegral(cosinePdf), 1, 1e-9)
        << "cosinePdf must integrate to 1 over the hemisphere: cos(theta) / pi (§27.5.5)";
}

TEST(Unit, Task1_LambertianFurnaceIsItsAlbedo) {
    for (double degrees : kAngles) {
        const glm::dvec3 wo = dir(radians(degrees));
        const double a =
            albedoByQuadrature([&](const glm::dvec3& wi) { return lambertian(0.8, wi, wo); });
        EXPECT_NEAR(a, 0.8, 1e-8) << "a Lambertian surface of albedo 0.8 reflects 0.8 of the "
                                     "light from every direction (§27.5.2); at "
                                  << degrees << " degrees it reflects " << a;
    }
}

// ---------------------------------------------------------------- Task 27.2

constexpr const char* kPhongHint =
    "Normalized Phong is (n + 2) / (2 pi) cos^n(alpha), alpha the angle between wi and the mirror "
    "direction of wo (§27.5.3).";
constexpr const char* kBlinnHint =
    "Normalized Blinn-Phong is (n + 2) (n + 4) / (8 pi (2^(-n/2) + n)) cos^n(theta_h), theta_h "
    "the half vector's angle from the normal (§27.5.3).";

TEST(Unit, Task2_PhongValues) {
    for (double n : {1.0, 6.0, 50.0}) {
        const glm::dvec3 wo = dir(0.6, 0.4);
        EXPECT_NEAR(phong(n, mirror(wo), wo), (n + 2) / (2 * kPi), 1e-12 * n)
            << "at the mirror direction the lobe is at its peak (n + 2) / (2 pi). " << kPhongHint;
        const glm::dvec3 wi = dir(0.9, 3.0);
        // cos(alpha) from the angles: wo's mirror has the same polar angle, azimuth + pi.
        const double cosAlpha = std::cos(0.9) * std::cos(0.6) +
                                std::sin(0.9) * std::sin(0.6) * std::cos(3.0 - (0.4 + kPi));
        EXPECT_NEAR(phong(n, wi, wo), (n + 2) / (2 * kPi) * std::pow(std::max(0.0, cosAlpha), n),
                    1e-12 * n)
            << kPhongHint;
    }
}

TEST(Unit, Task2_PhongAndBlinnPhongReflectEverythingAtNormalIncidence) {
    for (double n : {0.0, 1.0, 6.0, 50.0, 400.0}) {
        const glm::dvec3 wo(0, 0, 1);
        const double p = albedoByQuadrature([&](const glm::dvec3& wi) { return phong(n, wi, wo); });
        EXPECT_NEAR(p, 1, 1e-6) << "Phong with n = " << n << " reflects " << p
                                << " of the light at normal incidence, not all of it: the "
                                   "normalization (n + 2) / (2 pi) is missing or wrong. "
                                << kPhongHint;
        const double b =
            albedoByQuadrature([&](const glm::dvec3& wi) { return blinnPhong(n, wi, wo); });
        EXPECT_NEAR(b, 1, 1e-6) << "Blinn-Phong with n = " << n << " reflects " << b
                                << " of the light at normal incidence, not all of it: its "
                                   "normalization is missing, or is the approximation "
                                   "(n + 8) / (8 pi). "
                                << kBlinnHint;
    }
}

TEST(Unit, Task2_PhongSamplesFitTheirDensity) {
    const double n = 6;
    const glm::dvec3 wo = dir(radians(40), 0.5);
    expectFits(fitDirections([&](glm::dvec2 u) { return samplePhong(n, wo, u); },
                             [&](const glm::dvec3& wi) { return phongPdf(n, wo, wi); }, kFitSamples,
                             200),
               "the Phong lobe (n = 6) at 40 degrees",
               "cos(alpha) = u.x^(1 / (n + 1)) about the mirror direction gives the density "
               "(n + 1) / (2 pi) cos^n(alpha): the exponent n + 1, not n, in both (§27.5.5).");
}

TEST(Unit, Task2_BlinnPhongSamplesFitTheirDensity) {
    const double n = 6;
    const glm::dvec3 wo = dir(radians(40), 0.5);
    expectFits(fitDirections([&](glm::dvec2 u) { return sampleBlinnPhong(n, wo, u); },
                             [&](const glm::dvec3& wi) { return blinnPhongPdf(n, wo, wi); },
                             kFitSamples, 210),
               "Blinn-Phong (n = 6) at 40 degrees",
               "The half vector h has density (n + 1) / (2 pi) cos^n(theta_h); wi = 2 (wo . h) h "
               "- wo has that density times the Jacobian 1 / (4 wo . h) (§27.5.5).");
}

TEST(Unit, Task2_DensitiesIntegrateToOneLessTheMassBelow) {
    const glm::dvec3 wo(0, 0, 1);
    for (double n : {1.0, 6.0, 50.0}) {
        const double p =
            hemisphereIntegral([&](const glm::dvec3& wi) { return phongPdf(n, wo, wi); });
        EXPECT_NEAR(p, 1, 1e-6) << "at normal incidence the Phong lobe lies wholly above the "
                                   "surface, so its density must integrate to 1, not "
                                << p << " (n = " << n << "). " << kPhongHint;
        // Half vectors more than 45 degrees from the normal reflect wo below the surface:
        // their share is cos(45)^(n + 1).
        const double below = std::pow(std::sqrt(0.5), n + 1);
        const double b =
            hemisphereIntegral([&](const glm::dvec3& wi) { return blinnPhongPdf(n, wo, wi); });
        EXPECT_NEAR(b, 1 - below, 1e-6)
            << "at normal incidence the Blinn-Phong density of wi must integrate to 1 less the "
               "share of half vectors past 45 degrees, (1/sqrt 2)^(n + 1) = "
            << below << ", not to " << b << " (n = " << n
            << "): the half vector's density times 1 / (4 wo . h) (§27.5.5)";
    }
}

TEST(Unit, Task2_Reciprocity) {
    expectReciprocal([](const glm::dvec3& a, const glm::dvec3& b) { return phong(6, a, b); },
                     "Phong", kPhongHint);
    expectReciprocal([](const glm::dvec3& a, const glm::dvec3& b) { return blinnPhong(6, a, b); },
                     "Blinn-Phong", kBlinnHint);
}

TEST(Unit, Task2_EnergyConserved) {
    for (double n : {0.0, 6.0, 20.0})
        for (double degrees : kAngles) {
            const glm::dvec3 wo = dir(radians(degrees));
            const auto tag = " with n = " + std::to_string(int(n)) + " at " +
                             std::to_string(degrees) + " degrees";
            expectAtMostOne(furnace([&](const glm::dvec3& wi) { return phong(n, wi, wo); },
                                    kFurnaceSamples, 300 + int(degrees)),
                            "Phong" + tag, kPhongHint);
            expectAtMostOne(furnace([&](const glm::dvec3& wi) { return blinnPhong(n, wi, wo); },
                                    kFurnaceSamples, 400 + int(degrees)),
                            "Blinn-Phong" + tag, kBlinnHint);
        }
}

// ---------------------------------------------------------------- Task 27.3

constexpr const char* kGgxHint =
    "GGX is D(h) = alpha^2 / (pi cos^4 (alpha^2 + tan^2)^2), Smith's G1 = 2 / (1 + sqrt(1 + "
    "alpha^2 tan^2)), and Cook-Torrance D G1(wi) G1(wo) F / (4 cos_i cos_o) (§27.8.2, §27.8.3).";

// The header's formulas in their tangent form, as written there.
double ggxByTangent(double alpha, double cosH) {
    const double tan2 = (1 - cosH * cosH) / (cosH * cosH);
    const double c4 = cosH * cosH * cosH * cosH;
    return alpha * alpha / (kPi * c4 * (alpha * alpha + tan2) * (alpha * alpha + tan2));
}
double smithByTangent(double alpha, double cosTheta) {
    const double tan2 = (1 - cosTheta * cosTheta) / (cosTheta * cosTheta);
    return 2 / (1 + std::sqrt(1 + alpha * alpha * tan2));
}

TEST(Unit, Task3_MatchesTheTangentForms) {
    for (double alpha : {0.1, 0.5, 1.0})
        for (double theta : {0.0, 0.4, 1.0, 1.4}) {
            const double c = std::cos(theta);
            const double d = ggxByTangent(alpha, c);
            EXPECT_NEAR(ggxD(alpha, dir(theta, 1.0)), d, 1e-10 * d) << kGgxHint;
            EXPECT_NEAR(smithG1(alpha, dir(theta, 2.0)), smithByTangent(alpha, c), 1e-12)
                << kGgxHint;
        }
    for (const auto& [wi, wo] : pairsAbove(50, 3)) {
        const double alpha = 0.4, f0 = 0.3;
        const glm::dvec3 half = (wi + wo) / glm::length(wi + wo);
        const double f = f0 + (1 - f0) * std::pow(1 - glm::dot(wo, half), 5);
        const double expect = ggxByTangent(alpha, half.z) * smithByTangent(alpha, wi.z) *
                              smithByTangent(alpha, wo.z) * f / (4 * wi.z * wo.z);
        ASSERT_NEAR(cookTorrance(alpha, f0, wi, wo), expect, 1e-9 * expect)
            << "Cook-Torrance with Schlick's F = f0 + (1 - f0)(1 - wo . h)^5 (§27.8.1). "
            << kGgxHint;
    }
}

TEST(Unit, Task3_GgxIsNormalized) {
    for (double alpha : {0.1, 0.5, 1.0}) {
        const double m =
            hemisphereIntegral([&](const glm::dvec3& h) { return ggxD(alpha, h) * h.z; });
        EXPECT_NEAR(m, 1, 1e-6) << "D(h) cos(theta_h) must integrate to 1 over the hemisphere "
                                   "(the microfacets' projected area is the surface's), not "
                                << m << " (alpha " << alpha << "). " << kGgxHint;
    }
}

// The roughest metal in closed form: at alpha = 1, D = 1 / pi everywhere, and at normal
// incidence G1(wo) = 1, G1(wi) = 2 c / (1 + c) and the albedo is the integral of c / (1 + c)
// over c in [0, 1], 1 - ln 2.
TEST(Unit, Task3_RoughestMetalAtNormalIncidence) {
    const glm::dvec3 wo(0, 0, 1);
    const double a =
        albedoByQuadrature([&](const glm::dvec3& wi) { return cookTorrance(1, 1, wi, wo); });
    EXPECT_NEAR(a, 1 - std::log(2.0), 1e-6)
        << "Cook-Torrance with alpha = 1 and f0 = 1 must reflect 1 - ln 2 = 0.3069 at normal "
           "incidence, not "
        << a << ": check the 4 cos_i cos_o in the denominator and G1's square root. " << kGgxHint;
}

TEST(Unit, Task3_GgxSamplesFitTheirDensity) {
    const double alpha = 0.5;
    const glm::dvec3 wo = dir(radians(40), 0.5);
    expectFits(fitDirections([&](glm::dvec2 u) { return sampleGgx(alpha, wo, u); },
                             [&](const glm::dvec3& wi) { return ggxPdf(alpha, wo, wi); },
                             kFitSamples, 310),
               "GGX (alpha 0.5) at 40 degrees",
               "h drawn with tan^2(theta_h) = alpha^2 u.x / (1 - u.x) has density D(h) "
               "cos(theta_h); wi = 2 (wo . h) h - wo has that density times the Jacobian of the "
               "half vector, 1 / (4 wo . h) (§27.5.5, §27.8.3).");
}

TEST(Unit, Task3_DensityIntegratesToOneLessTheMassBelow) {
    const glm::dvec3 wo(0, 0, 1);
    for (double alpha : {0.2, 0.5, 1.0}) {
        // At normal incidence h past 45 degrees reflects below: P(tan > 1) = alpha^2 / (1 +
        // alpha^2).
        const double below = alpha * alpha / (1 + alpha * alpha);
        const double m =
            hemisphereIntegral([&](const glm::dvec3& wi) { return ggxPdf(alpha, wo, wi); });
        EXPECT_NEAR(m, 1 - below, 1e-6)
            << "at normal incidence the GGX density of wi must integrate to 1 less the share of "
               "half vectors past 45 degrees, alpha^2 / (1 + alpha^2) = "
            << below << ", not to " << m
            << ": D(h) cos(theta_h) times the Jacobian 1 / (4 wo . h) (§27.5.5)";
    }
}

TEST(Unit, Task3_Reciprocity) {
    expectReciprocal(
        [](const glm::dvec3& a, const glm::dvec3& b) { return cookTorrance(0.4, 0.3, a, b); },
        "Cook-Torrance", kGgxHint);
}

TEST(Unit, Task3_EnergyConserved) {
    for (double alpha : {0.3, 0.6, 1.0})
        for (double degrees : kAngles) {
            const glm::dvec3 wo = dir(radians(degrees));
            expectAtMostOne(
                furnace([&](const glm::dvec3& wi) { return cookTorrance(alpha, 1, wi, wo); },
                        kFurnaceSamples, 500 + int(degrees)),
                "Cook-Torrance (f0 = 1, alpha " + std::to_string(alpha) + ") at " +
                    std::to_string(degrees) + " degrees",
                kGgxHint);
        }
}

// ---------------------------------------------------------------- Task 27.4

constexpr const char* kOrenNayarHint =
    "Fujii's Oren-Nayar is albedo (A + B s / t), A = 1 / (pi + (pi / 2 - 2 / 3) sigma), B = "
    "sigma A, s = wi . wo - cos_i cos_o, t = max(cos_i, cos_o) where s > 0 and 1 elsewhere "
    "(§27.8.4).";

// The same model written with the angles themselves.
double orenNayarByAngles(double albedo, double sigma, double ti, double pi, double to, double po) {
    const double A = 1 / (kPi + (kPi / 2 - 2.0 / 3) * sigma), B = sigma * A;
    const double s = std::sin(ti) * std::sin(to) * std::cos(pi - po);
    const double t = s > 0 ? std::cos(std::min(ti, to)) : 1.0;
    return albedo * A + albedo * B * s / t;
}

TEST(Unit, Task4_MatchesTheAngleForm) {
    cg::Rng rng(7, 4);
    for (double sigma : {0.0, 0.3, 1.0})
        for (int i = 0; i < 40; ++i) {
            const double ti = 1.5 * rng.uniformDouble(), to = 1.5 * rng.uniformDouble();
            const double pi = 6.28 * rng.uniformDouble(), po = 6.28 * rng.uniformDouble();
            const double expect = orenNayarByAngles(0.7, sigma, ti, pi, to, po);
            ASSERT_NEAR(orenNayar(0.7, sigma, dir(ti, pi), dir(to, po)), expect, 1e-12)
                << "sigma " << sigma << ", theta_i " << ti << ", theta_o " << to
                << ". A swapped with B, or t not the larger cosine? " << kOrenNayarHint;
        }
}

TEST(Unit, Task4_NormalIncidenceAlbedo) {
    for (double sigma : {0.0, 0.5, 1.0}) {
        const glm::dvec3 wo(0, 0, 1);
        const double a =
            albedoByQuadrature([&](const glm::dvec3& wi) { return orenNayar(1, sigma, wi, wo); });
        // At normal incidence s = 0 for every wi, so f = A and the albedo is pi A.
        const double expect = kPi / (kPi + (kPi / 2 - 2.0 / 3) * sigma);
        EXPECT_NEAR(a, expect, 1e-8)
            << "sigma " << sigma
            << ": at normal incidence s = 0, so the "
               "albedo is pi A = "
            << expect << ", not " << a << ". A and B swapped? " << kOrenNayarHint;
    }
}

TEST(Unit, Task4_Reciprocity) {
    expectReciprocal(
        [](const glm::dvec3& a, const glm::dvec3& b) { return orenNayar(0.9, 0.6, a, b); },
        "Oren-Nayar", kOrenNayarHint);
}

TEST(Unit, Task4_EnergyConserved) {
    for (double sigma : {0.1, 0.2, 0.5, 1.0})
        for (double degrees : kAngles) {
            const glm::dvec3 wo = dir(radians(degrees));
            expectAtMostOne(
                furnace([&](const glm::dvec3& wi) { return orenNayar(1, sigma, wi, wo); },
                        kFurnaceSamples, 600 + int(degrees)),
                "Oren-Nayar (sigma " + std::to_string(sigma) + ") at " + std::to_string(degrees) +
                    " degrees",
                std::string("The qualitative model's A = 1 - 0.5 s / (s + 0.33) and B = 0.45 s / "
                            "(s + 0.09) reflect more than they receive at grazing angles. ") +
                    kOrenNayarHint);
        }
}

} // namespace
