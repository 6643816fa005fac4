// Lab 32 unit tests: each task against closed forms, with fixed seeds; statistical checks use
// |z| < 5 with the standard error measured from the samples themselves.
#include "support.h"

#include <cg/rng.h>
#include <cmath>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <numbers>

using namespace lab32;
using namespace lab32::testing;

namespace {

constexpr double kPi = std::numbers::pi;
const glm::dvec3 kTilted = glm::normalize(glm::dvec3(0.3, -0.8, 0.52));

DirectionSample draw(Sampler s, const glm::dvec3& n, double u1, double u2) {
    return s == Sampler::Uniform ? sampleUniformHemisphere(n, u1, u2)
                                 : sampleCosineHemisphere(n, u1, u2);
}

// ---- Task 32.1: hemisphere sampling

TEST(Unit, Task1_DirectionsAreUnitAndAboveTheSurface) {
    cg::Rng rng(seeded(7));
    for (Sampler s : {Sampler::Uniform, Sampler::Cosine})
        for (int i = 0; i < 2000; ++i) {
            const DirectionSample d = draw(s, kTilted, rng.uniformDouble(), rng.uniformDouble());
            ASSERT_NEAR(glm::length(d.direction), 1.0, 1e-12)
                << "Task 32.1: directions must be unit (§30.3.6, §30.3.8)";
            ASSERT_GE(glm::dot(d.direction, kTilted), -1e-12)
                << "Task 32.1: a direction below the surface: build it in the normal's frame "
                   "(fromLocal, §30.3.6, §30.3.8)";
            ASSERT_NEAR(d.pdf, hemispherePdf(s, kTilted, d.direction), 1e-9)
                << "Task 32.1: the pdf returned with a sample must be hemispherePdf at that "
                   "direction (§30.3.6, §30.3.8)";
        }
}

// E[cos theta] is 1/2 for uniform directions and 2/3 for cosine-weighted ones; a cosine
// sampler that forgets the square root on the disk radius gives pi/4 instead.
TEST(Unit, Task1_CosineMomentsMatchTheirPdfs) {
    for (auto [s, expected] : {std::pair{Sampler::Uniform, 0.5}, {Sampler::Cosine, 2.0 / 3.0}}) {
        cg::Rng rng(seeded(11));
        cg::RunningStats c;
        for (int i = 0; i < 40000; ++i)
            c.add(glm::dot(kTilted,
                           draw(s, kTilted, rng.uniformDouble(), rng.uniformDouble()).direction));
        EXPECT_LT(std::abs(cg::zScore(c, expected)), 5.0)
            << (s == Sampler::Uniform ? "uniform" : "cosine")
            << " sampler: E[cos theta] = " << c.mean() << ", expected " << expected
            << ". Cosine-weighted: a uniform point on the disk needs r = sqrt(u1) (§30.3.8)";
    }
}

// Each pdf integrates to 1 over the sphere of directions (estimated with uniform directions
// on the whole sphere, pdf 1 / (4 pi)).
TEST(Unit, Task1_PdfsIntegrateToOne) {
    for (Sampler s : {Sampler::Uniform, Sampler::Cosine}) {
        cg::Rng rng(seeded(5));
        cg::RunningStats integral;
        for (int i = 0; i < 40000; ++i) {
            const double z = 2 * rng.uniformDouble() - 1, phi = 2 * kPi * rng.uniformDouble();
            const double r = std::sqrt(1 - z * z);
            const glm::dvec3 w(r * std::cos(phi), r * std::sin(phi), z);
            integral.add(hemispherePdf(s, kTilted, w) * 4 * kPi);
        }
        EXPECT_LT(std::abs(cg::zScore(integral, 1.0)), 5.0)
            << "Task 32.1: the density integrates to " << integral.mean()
            << ", not 1 (§30.3.6, §30.3.8: uniform 1 / (2 pi), cosine cos(theta) / pi)";
    }
    EXPECT_EQ(hemispherePdf(Sampler::Cosine, kTilted, -kTilted), 0.0)
        << "Task 32.1: no density below the surface";
}

// ---- Task 32.2: the BSDF

TEST(Unit, Task2_LambertianIsAlbedoOverPi) {
    cg::Material m;
    m.diffuse = {0.5f, 0.25f, 1.0f};
    const glm::dvec3 n(0, 1, 0), wi = glm::normalize(glm::dvec3(1, 1, 0)), wo(0, 1, 0);
    const glm::vec3 f = bsdf(m, n, wi, wo);
    const char* hint = "Task 32.2: a Lambertian surface's BSDF is rho_d / pi (§32.3)";
    EXPECT_NEAR(f.r, 0.5 / kPi, 1e-6) << hint;
    EXPECT_NEAR(f.g, 0.25 / kPi, 1e-6) << hint;
    EXPECT_NEAR(f.b, 1.0 / kPi, 1e-6) << hint;
    EXPECT_EQ(bsdf(m, n, -wi, wo), glm::vec3(0.0f)) << "Task 32.2: light from below the surface";
    EXPECT_EQ(bsdf(m, n, wi, -wo), glm::vec3(0.0f)) << "Task 32.2: a viewer below the surface";
}

TEST(Unit, Task2_GlossyPeakAndReciprocity) {
    cg::Material m;
    m.diffuse = glm::vec3(0.2f);
    m.glossy = glm::vec3(0.7f);
    m.shininess = 40;
    const glm::dvec3 n(0, 0, 1), wi = glm::normalize(glm::dvec3(0.4, 0.1, 1));
    const glm::dvec3 mirror(-wi.x, -wi.y, wi.z);
    // At the mirror direction the half vector is the normal: cos(theta_h) = 1.
    EXPECT_NEAR(bsdf(m, n, wi, mirror).r, 0.2 / kPi + 0.7 * 48 / (8 * kPi), 1e-5)
        << "Task 32.2: the lobe's peak is rho_s (s + 8) / (8 pi) (§32.3)";
    const glm::dvec3 wo = glm::normalize(glm::dvec3(-0.2, 0.5, 0.7));
    EXPECT_NEAR(bsdf(m, n, wi, wo).g, bsdf(m, n, wo, wi).g, 1e-6)
        << "Task 32.2: f(wi, wo) = f(wo, wi) (§32.3)";
}

// ---- Task 32.3: light sampling

cg::Scene lampAlone() {
    cg::Scene s;
    s.materials.push_back(cg::Material{"lamp", glm::vec3(0), glm::vec3(0), 1, glm::vec3(2.0f)});
    s.triangles = cg::loadObj(std::string(CG_LAB_DATA_DIR) + "/light.obj", 0);
    return s;
}

TEST(Unit, Task3_PointsAreUniformOnTheLight) {
    const cg::Scene s = lampAlone();
    const Lights lights = findLights(s);
    cg::Rng rng(seeded(3));
    cg::RunningStats x, x2, z;
    for (int i = 0; i < 20000; ++i) {
        const LightSample l = sampleLight(lights, rng.uniformDouble(), rng.uniformDouble(),
                                          /*u3=*/rng.uniformDouble());
        ASSERT_NEAR(l.point.y, 1.99, 1e-12)
            << "Task 32.3: the point must lie on the light (§32.5.2)";
        ASSERT_LE(std::max(std::abs(l.point.x), std::abs(l.point.z)), 0.25 + 1e-12);
        ASSERT_NEAR(l.pdfArea, 1.0 / 0.25, 1e-9)
            << "Task 32.3: p_A = 1 / total area: 0.25 m^2 of light";
        ASSERT_NEAR(l.normal.y, -1.0, 1e-12)
            << "Task 32.3: the light's face normal; this lamp faces down";
        ASSERT_EQ(l.radiance, glm::vec3(2.0f)) << "Task 32.3: the light's emission";
        x.add(l.point.x);
        x2.add(l.point.x * l.point.x);
        z.add(l.point.z);
    }
    // Uniform on [-1/4, 1/4]^2: E[x] = E[z] = 0, E[x^2] = (1/2)^2 / 12.
    const char* uniform = "Task 32.3: points uniform in area have mean 0 here (§32.5.2)";
    EXPECT_LT(std::abs(cg::zScore(x, 0.0)), 5.0) << uniform;
    EXPECT_LT(std::abs(cg::zScore(z, 0.0)), 5.0) << uniform;
    EXPECT_LT(std::abs(cg::zScore(x2, 0.25 / 12)), 5.0)
        << "points are not uniform in area: a triangle needs sqrt(u2) (§32.5.2)";
}

TEST(Unit, Task3_AreaToSolidAngle) {
    EXPECT_NEAR(lightPdfSolidAngle(2.0, 3.0, 0.5), 2.0 * 9.0 / 0.5, 1e-12)
        << "Task 32.3: p_w = p_A r^2 / cos(theta_light) (§32.5.2)";
    EXPECT_EQ(lightPdfSolidAngle(2.0, 3.0, -0.5), 0.0) << "Task 32.3: the light's back faces away";
}

// The irradiance the lamp gives a point below it, estimated with light samples, against the
// exact irradiance from a polygon of uniform radiance L (Lambert): E = L/2 sum over edges of
// the angle each edge subtends times the cosine of its plane with the normal.
TEST(Unit, Task3_IrradianceFromTheLampMatchesLambert) {
    const cg::Scene s = lampAlone();
    const Lights lights = findLights(s);
    const glm::dvec3 x(0.3, 0.0, 0.2), n(0, 1, 0);
    const glm::dvec3 corners[4] = {
        {-0.25, 1.99, -0.25}, {0.25, 1.99, -0.25}, {0.25, 1.99, 0.25}, {-0.25, 1.99, 0.25}};
    double exact = 0.0;
    for (int i = 0; i < 4; ++i) {
        const glm::dvec3 a = glm::normalize(corners[i] - x),
                         b = glm::normalize(corners[(i + 1) % 4] - x);
        exact += std::acos(glm::dot(a, b)) * glm::dot(glm::normalize(glm::cross(a, b)), n);
    }
    exact = std::abs(exact) * 2.0 / 2.0; // L = 2
    cg::Rng rng(seeded(9));
    cg::RunningStats e;
    for (int i = 0; i < 20000; ++i) {
        const LightSample l = sampleLight(lights, rng.uniformDouble(), rng.uniformDouble(),
                                          /*u3=*/rng.uniformDouble());
        const glm::dvec3 d = l.point - x;
        const double r = glm::length(d);
        const double cosSurface = glm::dot(n, d) / r, cosLight = -glm::dot(l.normal, d) / r;
        const double pdf = lightPdfSolidAngle(l.pdfArea, r, cosLight);
        e.add(pdf > 0 ? l.radiance.r * cosSurface / pdf : 0.0);
    }
    EXPECT_LT(std::abs(cg::zScore(e, exact)), 5.0)
        << "irradiance " << e.mean() << " +- " << e.standardError() << ", exact " << exact
        << ": a density per square metre becomes one per steradian with r^2 / cos(theta_light), "
           "the geometry term (§32.5.2)";
}

// ---- Task 32.4: the power heuristic

TEST(Unit, Task4_WeightsSumToOne) {
    const char* hint = "Task 32.4: w = pA^2 / (pA^2 + pB^2) (§31.18.4)";
    EXPECT_NEAR(powerHeuristic(1, 1), 0.5, 1e-12) << hint;
    EXPECT_NEAR(powerHeuristic(2, 1), 0.8, 1e-12) << hint;
    EXPECT_NEAR(powerHeuristic(3, 0), 1.0, 1e-12) << hint << "; the other strategy cannot draw it";
    for (double a : {1e-6, 0.3, 1.0, 7.0, 1e4})
        for (double b : {1e-3, 0.5, 2.0, 1e5})
            EXPECT_NEAR(powerHeuristic(a, b) + powerHeuristic(b, a), 1.0, 1e-12)
                << "the weights of the two ways to draw one sample must sum to 1 (§31.18.4)";
}

// ---- Task 32.5: ray origins

TEST(Unit, Task5_OffsetLeavesTheSurfaceAndStaysClose) {
    const glm::dvec3 n = glm::normalize(glm::dvec3(1, 2, -2));
    for (double size : {1e-3, 1.0, 1e5}) {
        const glm::dvec3 p = glm::dvec3(0.4, -0.3, 0.2) * size;
        const double h = glm::dot(offsetOrigin(p, n, size) - p, n);
        EXPECT_GT(h, 1e-7 * size) << "at scene size " << size
                                  << ": too close to the surface for "
                                     "a single-precision hit point (§32.5.1)";
        EXPECT_LT(h, 1e-3 * size) << "at scene size " << size
                                  << ": so far off that light "
                                     "leaks through thin walls and contact shadows vanish";
        EXPECT_LT(glm::length(offsetOrigin(p, n, size) - p - h * n), 1e-9 * size)
            << "Task 32.5: offset along the normal only (§32.5.1)";
    }
}

// ---- Task 32.6: the path tracer

// The white furnace: every pixel's radiance is Le / (1 - a) exactly, for every strategy.
// Missing cosines, missing pdfs, MIS weights that double-count or lose light, and roulette
// without reweighting all move the mean by many standard errors. (Light samples without MIS
// are left out: near the furnace's edges a light sample's weight r^2 / cos goes to zero,
// its contribution grows as 1 / r^2, and its variance is infinite; MIS bounds it.)
TEST(Unit, Task6_WhiteFurnace) {
    const cg::Scene s = furnace(glm::vec3(0.5f), glm::vec3(0.5f));
    const char* names[] = {"NEE + MIS", "cosine bounces", "uniform bounces"};
    const Strategy strategies[] = {{Sampler::Cosine, true, true},
                                   {Sampler::Cosine, false, false},
                                   {Sampler::Uniform, false, false}};
    for (int k = 0; k < 3; ++k) {
        const ImageMean m = imageMean(renderScene(s, 8, 16, 1 + k, strategies[k]), 1);
        EXPECT_LT(std::abs(m.z(1.0)), 5.0)
            << names[k] << ": the furnace's radiance is " << m.mean << " +- "
            << std::sqrt(m.variance) << ", exactly 1 = Le / (1 - albedo) (z = " << m.z(1.0)
            << "). Check: the throughput f cos(theta) / pdf (§32.5); light samples need the "
               "geometry term (§32.5.2); MIS weights that sum to 1 (§31.18.4); Russian roulette "
               "divides by the survival probability (§32.5.2)";
    }
}

} // namespace
