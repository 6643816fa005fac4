// Lab 26-radiometry: Unit tests (each task against closed forms worked out in the comments and
// references written independently here) and Images (the pictures made through the student's
// functions against references made by the solution). Extremes and bad input are in
// extremes_test.cpp, the cross-check against Boost.Math's quadrature in reference_test.cpp.
// Test names carry the task id (Task2_ = Task 26.2).
#include "cg/testing.h"
#include "pictures.h"
#include "radiometry.h"
#include "support.h"
#include <cmath>
#include <gtest/gtest.h>

using namespace rad;
using namespace radtest;

// ---------------------------------------------------------------- Task 26.1

// On the axis, cos theta = d / sqrt(d^2 + r^2): r = d gives 2 pi (1 - 1/sqrt 2); r = sqrt(3) d
// gives cos theta = 1/2 and pi; the solid angle depends only on r / d.
TEST(Unit, Task1_DiskSolidAngleValues) {
    const char* hint = "the cap's area 2 pi (1 - cos theta), cos theta = d / sqrt(d^2 + r^2) "
                       "(§26.6.3, §26.6.4)";
    EXPECT_NEAR(diskSolidAngle(1, 1), 2 * M_PI * (1 - 1 / std::sqrt(2.0)), 1e-14) << hint;
    EXPECT_NEAR(diskSolidAngle(std::sqrt(3.0), 1), M_PI, 1e-14) << hint;
    EXPECT_NEAR(diskSolidAngle(3, 2) / diskSolidAngle(1.5, 1), 1.0, 1e-14)
        << "scale both lengths by 2: the same solid angle. " << hint;
}

// The octant x, y, z >= 0 is an eighth of the sphere, 4 pi / 8; scaling a vertex's distance,
// or going round the other way, changes nothing.
TEST(Unit, Task1_TriangleOctant) {
    const char* hint = "Van Oosterom and Strackee: tan(Omega / 2) = |a . (b x c)| / (|a||b||c| + "
                       "(a . b)|c| + (a . c)|b| + (b . c)|a|) (§26.6.4)";
    EXPECT_NEAR(triangleSolidAngle({1, 0, 0}, {0, 1, 0}, {0, 0, 1}), M_PI / 2, 1e-14) << hint;
    EXPECT_NEAR(triangleSolidAngle({1, 0, 0}, {0, 0, 1}, {0, 1, 0}), M_PI / 2, 1e-14)
        << "the other way round: the solid angle is not signed. " << hint;
    EXPECT_NEAR(triangleSolidAngle({5, 0, 0}, {0, 0.1, 0}, {0, 0, 2}), M_PI / 2, 1e-14)
        << "a vertex farther along the same direction spans the same directions. " << hint;
}

// Girard's theorem (support.h) on triangles of many shapes and sizes, seen from the origin.
TEST(Unit, Task1_TriangleMatchesGirard) {
    cg::Rng rng(261);
    for (int i = 0; i < 200; ++i) {
        const auto point = [&] {
            return glm::dvec3(rng.uniformDouble() - 0.5, rng.uniformDouble() - 0.5,
                              0.3 + rng.uniformDouble());
        };
        const glm::dvec3 a = point(), b = point(), c = point();
        const double want = girardSolidAngle(a, b, c);
        if (want < 1e-3) continue; // Girard's sum of angles loses digits on slivers
        ASSERT_NEAR(triangleSolidAngle(a, b, c), want, 1e-10 * want)
            << "triangle " << i << ": Girard's spherical excess gives " << want
            << " sr (§26.6.4)";
    }
}

// A rectangle of half-sides p and q, centred on the axis at distance d, subtends
// 4 asin(p q / sqrt((p^2 + d^2)(q^2 + d^2))): the sum of its two triangles must give it.
TEST(Unit, Task1_RectangleFromTwoTriangles) {
    for (const auto& [p, q, d] : {std::tuple{1.0, 1.0, 1.0}, {0.2, 3.0, 0.5}, {10.0, 0.01, 2.0}}) {
        const glm::dvec3 c00(-p, -q, d), c10(p, -q, d), c11(p, q, d), c01(-p, q, d);
        const double want = 4 * std::asin(p * q / std::sqrt((p * p + d * d) * (q * q + d * d)));
        EXPECT_NEAR(triangleSolidAngle(c00, c10, c11) + triangleSolidAngle(c00, c11, c01), want,
                    1e-13)
            << "rectangle " << 2 * p << " x " << 2 * q << " m at " << d << " m (§26.6.4)";
    }
}

// ---------------------------------------------------------------- Task 26.2

// Below the centre, E = L times the projected solid angle of the cap, pi sin^2(theta):
// E = pi L r^2 / (r^2 + h^2); r = h gives pi L / 2. The irradiance scales with L, and depends
// on the offset's size, not its sign.
TEST(Unit, Task2_OnAxisIrradiance) {
    const char* hint = "E = (pi L / 2)(1 - x / y), the integral of L cos(theta) over the disk's "
                       "solid angle (§26.7.4)";
    EXPECT_NEAR(diskIrradiance({1, 1, 1}, 0), M_PI / 2, 1e-14) << hint;
    EXPECT_NEAR(diskIrradiance({0.5, 2, 3}, 0), 3 * M_PI * 0.25 / 4.25, 1e-14) << hint;
    EXPECT_NEAR(diskIrradiance({0.5, 1, 2}, -0.7), diskIrradiance({0.5, 1, 2}, 0.7), 1e-15)
        << "the disk is round: E depends on |offset| only";
    EXPECT_LT(diskIrradiance({0.5, 1, 1}, 2), diskIrradiance({0.5, 1, 1}, 1))
        << "farther off the axis, less light";
}

// Below the rim (a = r) of a disk at h: x = h^2, y = h sqrt(4 r^2 + h^2). With r = h = 1:
// E = (pi / 2)(1 - 1 / sqrt 5).
TEST(Unit, Task2_BelowTheRim) {
    EXPECT_NEAR(diskIrradiance({1, 1, 1}, 1), M_PI / 2 * (1 - 1 / std::sqrt(5.0)), 1e-14)
        << "at a = r the formula's y is h sqrt(4 r^2 + h^2) (§26.7.4)";
}

// ---------------------------------------------------------------- Task 26.3

// p_omega = p_A d^2 / cos(theta_light): 0.5 * 4 / 0.5 = 4; 0.1 * 9 / 1 = 0.9.
TEST(Unit, Task3_AreaToSolidAnglePdf) {
    const char* hint = "d omega = cos(theta_light) dA / d^2, so p_omega = p_A d^2 / "
                       "cos(theta_light): is the cosine at the light missing? (§26.6.5)";
    EXPECT_NEAR(areaToSolidAnglePdf(0.5, 2, 0.5), 4.0, 1e-14) << hint;
    EXPECT_NEAR(areaToSolidAnglePdf(0.1, 3, 1), 0.9, 1e-14) << hint;
}

namespace {
const char* kTooBright = "too bright: is the cosine at the receiver missing from the samples, "
                         "L cos(theta_receiver) / p (§26.7.4)? Or the density too small: "
                         "p_omega = p_A d^2 / cos(theta_light) (§26.6.5)";
const char* kTooDark = "too dark: is the density by solid angle missing the cosine at the "
                       "light, p_omega = p_A d^2 / cos(theta_light) (§26.6.5), or the area "
                       "density not 1 / (pi r^2), or the radius of a point r u1 instead of "
                       "r sqrt(u1)?";
} // namespace

// The z-test of each estimate against Task 26.2's closed form, below the centre, below the rim
// and beyond it (r = 0.5 m, h = 1 m, L = 2 W/(m^2 sr)), 20000 samples each.
TEST(Unit, Task3_AreaEstimateIsUnbiased) {
    const DiskLight light{0.5, 1.0, 2.0};
    cg::Rng rng(262);
    for (double a : {0.0, 0.5, 1.7})
        expectUnbiased(estimateIrradianceArea(light, {a, 0, 0}, 20000, rng),
                       diskIrradiance(light, a), kTooBright, kTooDark);
}

TEST(Unit, Task3_SolidAngleEstimateIsUnbiased) {
    const DiskLight light{0.5, 1.0, 2.0};
    cg::Rng rng(263);
    for (double a : {0.0, 0.5, 1.7})
        expectUnbiased(estimateIrradianceSolidAngle(light, {a, 0, 0}, 20000, rng),
                       diskIrradiance(light, a),
                       "too bright: the samples are L cos(theta_receiver) times the cone's solid "
                       "angle 2 pi (1 - cos theta_max), and 0 when the direction misses the disk "
                       "(§26.6.4)",
                       "too dark: does the cone hold the whole disk (sin theta_max = r / D), and "
                       "is cos theta = 1 - u1 (1 - cos theta_max), uniform in solid angle "
                       "(§26.6.4)?");
}

// Each estimator's own sample count, and the ranking the study shows: below a light of radius
// 10 h, directions over the hemisphere vary far less than points over the disk (most of whose
// area is far away and seen edge-on).
TEST(Unit, Task3_SolidAngleSamplingWinsUnderALargeLight) {
    const DiskLight light{10.0, 1.0, 1.0};
    cg::Rng rng(264);
    const cg::RunningStats byArea = estimateIrradianceArea(light, {0, 0, 0}, 20000, rng);
    const cg::RunningStats byCone = estimateIrradianceSolidAngle(light, {0, 0, 0}, 20000, rng);
    EXPECT_EQ(byArea.count(), 20000) << "one sample per point: n samples";
    EXPECT_EQ(byCone.count(), 20000) << "one sample per direction, misses included: n samples";
    EXPECT_GT(byArea.variance(), 10 * byCone.variance())
        << "variance by area " << byArea.variance() << ", by solid angle " << byCone.variance();
}

// ---------------------------------------------------------------- Task 26.4

// At normal incidence both reflectances are ((eta_i - eta_t) / (eta_i + eta_t))^2: 0.04 for
// glass (1.5) in air, the same from either side; Schlick's R0 is that number.
TEST(Unit, Task4_NormalIncidence) {
    const Reflectance r = fresnel(1, 1, 1.5);
    EXPECT_NEAR(r.s, 0.04, 1e-15) << "((1 - 1.5) / (1 + 1.5))^2 (§26.5)";
    EXPECT_NEAR(r.p, 0.04, 1e-15) << "((1 - 1.5) / (1 + 1.5))^2 (§26.5)";
    EXPECT_NEAR(fresnelUnpolarized(1, 1.5, 1), 0.04, 1e-15) << "the same from inside the glass";
}

TEST(Unit, Task4_SchlickAtNormalIncidenceIsR0) {
    const char* hint = "Schlick's R0 is the reflectance at normal incidence, "
                       "((eta_i - eta_t) / (eta_i + eta_t))^2: squared, and the same from "
                       "either side (§26.5.1)";
    EXPECT_NEAR(schlick(1, 1, 1.5), 0.04, 1e-15) << hint;
    EXPECT_NEAR(schlick(1, 1.5, 1), 0.04, 1e-15) << hint;
    EXPECT_NEAR(schlick(1, 1, 2.42), std::pow(1.42 / 3.42, 2), 1e-15) << "diamond. " << hint;
}

// Against the angle form of the Fresnel equations (support.h), written independently, at
// angles from 5 to 85 degrees, from air into glass and water and from glass below the
// critical angle.
TEST(Unit, Task4_MatchesSnellAngleForm) {
    for (const auto& [etaI, etaT] : {std::pair{1.0, 1.5}, {1.0, 1.33}, {1.5, 1.0}})
        for (int degrees = 5; degrees <= 85; degrees += 5) {
            const double theta = degrees * M_PI / 180;
            if (etaI * std::sin(theta) >= etaT) break; // past the critical angle
            const Reflectance want = snellAngleForm(theta, etaI, etaT);
            const Reflectance got = fresnel(std::cos(theta), etaI, etaT);
            EXPECT_NEAR(got.s, want.s, 1e-12)
                << degrees << " degrees, " << etaI << " to " << etaT << " (§26.5)";
            EXPECT_NEAR(got.p, want.p, 1e-12)
                << degrees << " degrees, " << etaI << " to " << etaT << " (§26.5)";
            EXPECT_NEAR(fresnelUnpolarized(std::cos(theta), etaI, etaT), 0.5 * (want.s + want.p),
                        1e-12)
                << "unpolarized light: the mean of s and p (§26.5.1)";
        }
}

// At Brewster's angle, tan theta_B = eta_t / eta_i, the parallel (p) reflectance vanishes and
// the perpendicular one does not: there i + t = 90 degrees, so R_s = sin^2(i - t) = cos^2(2t)
// = ((n^2 - 1) / (n^2 + 1))^2 = (1.25 / 3.25)^2 for glass, n = 1.5.
TEST(Unit, Task4_BrewsterAngleReflectsNoP) {
    const double brewster = std::atan(1.5);
    const Reflectance r = fresnel(std::cos(brewster), 1, 1.5);
    EXPECT_LT(r.p, 1e-20) << "R_p = " << r.p << " at Brewster's angle, R_s = " << r.s
                          << ": are s and p swapped? r_s pairs eta_i with cos i, r_p pairs "
                             "eta_t with cos i (§26.5)";
    EXPECT_NEAR(r.s, std::pow(1.25 / 3.25, 2), 1e-14) << "are s and p swapped? (§26.5)";
}

// Schlick against Fresnel over the whole range of angles, every 0.1 degree: from air into glass
// the largest error is 0.0357 (at 85 degrees); from glass into air, with the refracted angle's
// cosine, 0.0357 too (at 41.6 degrees, just before the critical angle). Both are below 0.04; a
// Schlick that used the incident angle from inside the glass would be off by 0.5 there.
TEST(Unit, Task4_SchlickErrorIsSmall) {
    for (const auto& [etaI, etaT] : {std::pair{1.0, 1.5}, {1.5, 1.0}}) {
        double worst = 0;
        for (int k = 0; k <= 900; ++k) {
            const double c = std::cos(k * M_PI / 1800);
            worst = std::max(worst,
                             std::abs(schlick(c, etaI, etaT) - fresnelUnpolarized(c, etaI, etaT)));
        }
        EXPECT_LT(worst, 0.04) << "largest |Schlick - Fresnel| from " << etaI << " into " << etaT
                               << ": " << worst
                               << ": R0 + (1 - R0)(1 - cos theta)^5, theta on the side of the "
                                  "smaller index (§26.5.1)";
        EXPECT_GT(worst, 0.03) << "Schlick is an approximation: it cannot match Fresnel exactly";
    }
}

// ---------------------------------------------------------------- Images

namespace {
const DiskLight kPictureLight{1.0, 1.0, 1.0};
}

TEST(Images, Task2_AnalyticIrradianceMap) {
    cg::testing::expectMatchesReference(
        "irradiance-analytic", analyticIrradianceMap(kPictureLight, 48),
        "A round bright spot under the light, fading smoothly away from it. Too bright far out "
        "or a ring: check the formula's y (§26.7.4).");
}

TEST(Images, Task3_MonteCarloIrradianceMap) {
    cg::testing::StatisticalCheck check;
    check.spp = 32;
    check.referenceSpp = 2048;
    check.seed = 7;
    check.tileSize = 8;
    cg::testing::expectConvergesTo(
        "irradiance-mc",
        [](int spp, uint64_t seed) { return monteCarloIrradianceMap(kPictureLight, 32, spp, seed); },
        check,
        "the estimate by area over the receiving plane: too bright far from the light means the "
        "cosine at the receiver is missing; too dark, a density missing the cosine at the light "
        "(§26.6.5, §26.7.4)");
}

TEST(Images, Task4_FresnelCurves) {
    cg::testing::expectMatchesReference(
        "fresnel", fresnelPicture().render(kPicturePixelsPerMm),
        "Reflectance against angle: both curves start at 0.04 and climb to 1 at 90 degrees; "
        "from glass the curves reach 1 at 41.8 degrees and stay there (§26.5, §26.5.1).");
}
