// Lab 26-radiometry at the edges (handouts/README.md: grazing incidence, total internal
// reflection, tiny and huge lights), and bad input. Each test names the failure it guards
// against. Expected values are closed forms or their series, derived in the comments.
#include "radiometry.h"
#include "support.h"
#include <cmath>
#include <gtest/gtest.h>

using namespace rad;
using namespace radtest;
using cg::testing::expectRefused;

// ---------------------------------------------------------------- Task 26.1

// Guards against: 1 - cos theta computed as a subtraction. With e = r / d = 1e-6, cos theta =
// 1 - 5e-13 keeps only 4 of its digits' difference from 1, and at e = 1e-9 rounds to exactly
// 1 (a solid angle of 0). The series: 1 - (1 + e^2)^(-1/2) = e^2 / 2 - 3 e^4 / 8 + ..., so
// Omega = pi e^2 (1 - 3 e^2 / 4), to 1e-24.
TEST(Extremes, Task1_TinyDiskKeepsItsDigits) {
    for (double e : {1e-6, 1e-9}) {
        const double want = M_PI * e * e * (1 - 0.75 * e * e);
        EXPECT_NEAR(diskSolidAngle(e, 1) / want, 1.0, 1e-12)
            << "r / d = " << e << ": got " << diskSolidAngle(e, 1) << " sr, want " << want
            << ": cancellation in 1 - cos theta; write it as r^2 / (sqrt(d^2 + r^2) "
               "(sqrt(d^2 + r^2) + d)) (§26.6.4)";
    }
}

// Guards against: the small-angle formula pi r^2 / d^2, which is right only for tiny disks and
// exceeds the hemisphere's 2 pi sr for r > 1.13 d. A disk of radius 1e6 d covers all but
// 2 pi d / sqrt(d^2 + r^2) = 2 pi (1e-6 - 5e-19) sr of the hemisphere; 1e9 d, all but 2 pi 1e-9.
TEST(Extremes, Task1_HugeDiskApproachesTheHemisphere) {
    for (double r : {1e6, 1e9}) {
        const double got = diskSolidAngle(r, 1);
        ASSERT_LE(got, 2 * M_PI) << "r / d = " << r << ": " << got
                                 << " sr is more than the whole hemisphere: the small-angle "
                                    "formula pi r^2 / d^2? The cap is 2 pi (1 - cos theta) "
                                    "(§26.6.4)";
        // 2 pi - got is known only to got's rounding, 1e-15 sr, a fraction 1e-15 r of it.
        EXPECT_NEAR((2 * M_PI - got) / (2 * M_PI / r), 1.0, 1e-15 * r)
            << "r / d = " << r << ": the disk leaves 2 pi d / sqrt(d^2 + r^2) sr of the "
               "hemisphere uncovered (§26.6.4)";
    }
}

// Guards against: atan instead of atan2 (or no care for the denominator's sign). A triangle
// whose vertices lie 120 degrees apart just below the viewer's horizon (z = -0.1) covers more
// than pi sr, and then the formula's denominator is negative. Girard's theorem gives the
// expected value (support.h).
TEST(Extremes, Task1_WideTriangleNeedsAtan2) {
    glm::dvec3 v[3];
    for (int k = 0; k < 3; ++k) {
        const double phi = 2 * M_PI * k / 3;
        v[k] = glm::dvec3(std::cos(phi), std::sin(phi), -0.1);
    }
    const double want = girardSolidAngle(v[0], v[1], v[2]);
    ASSERT_GT(want, M_PI);
    EXPECT_NEAR(triangleSolidAngle(v[0], v[1], v[2]), want, 1e-12)
        << "a triangle wider than pi sr: tan(Omega / 2) has a negative denominator; take "
           "Omega = 2 atan2(numerator, denominator) (§26.6.4)";
}

// ---------------------------------------------------------------- Task 26.2

// Guards against: (pi L / 2)(1 - x / y) with a tiny light, where x / y = 1 - 2e-12 and the
// subtraction keeps 4 digits. With e = r / h = 1e-6 the light is a point of power-like area
// pi r^2: E = L pi r^2 cos^2 / d^2 = pi L r^2 h^2 / (a^2 + h^2)^2, up to a relative O(e^2).
TEST(Extremes, Task2_TinyLightKeepsItsDigits) {
    const double r = 1e-6;
    for (double a : {0.0, 1.0, 3.0}) {
        const double want = M_PI * r * r / std::pow(a * a + 1, 2);
        const double got = diskIrradiance({r, 1.0, 1.0}, a);
        EXPECT_NEAR(got / want, 1.0, 1e-9)
            << "r = 1e-6 h at offset " << a << ": got " << got << " W/m^2, want " << want
            << ": cancellation in 1 - x / y; since y^2 - x^2 = 4 r^2 h^2, write it as "
               "4 r^2 h^2 / (y (y + x)) when x >= 0 (§26.7.4)";
    }
}

// Guards against: the same cancellation at grazing angles, on a receiver 1e4 heights from the
// axis of a light of radius h: it sees the light almost edge-on, E = pi L r^2 h^2 / a^4 (1 +
// O(r^2 / a^2)) = pi 1e-16 W/m^2, where 1 - x / y would be pure rounding.
TEST(Extremes, Task2_GrazingReceiverFarFromTheLight) {
    const double a = 1e4;
    const double want = M_PI / std::pow(a * a + 1, 2);
    const double got = diskIrradiance({1.0, 1.0, 1.0}, a);
    EXPECT_NEAR(got / want, 1.0, 1e-6)
        << "a receiver 1e4 h off the axis: got " << got << " W/m^2, want about " << want
        << ": cancellation in 1 - x / y (§26.7.4)";
}

// Guards against: overflow or NaN under a huge light, and the wrong branch when x < 0 (where
// 4 r^2 h^2 / (y (y + x)) is the one that cancels). Under a light of radius 1e6 h the sky is
// nearly all light: E = pi L r^2 / (r^2 + h^2) = pi L (1 - 1e-12) below the centre, and still
// within 1e-6 of pi L 1000 heights off the axis.
TEST(Extremes, Task2_HugeLightIsTheWholeSky) {
    const DiskLight huge{1e6, 1.0, 1.0};
    EXPECT_NEAR(diskIrradiance(huge, 0) / (M_PI / (1 + 1e-12)), 1.0, 1e-14)
        << "below the centre of a light of radius 1e6 h: pi L r^2 / (r^2 + h^2) (§26.7.4)";
    const double off = diskIrradiance(huge, 1000);
    EXPECT_TRUE(std::isfinite(off) && off <= M_PI && off > M_PI * (1 - 1e-6))
        << "1000 h off the axis under a light of radius 1e6 h: " << off
        << " W/m^2, not within 1e-6 of pi L (§26.7.4)";
    EXPECT_TRUE(std::isfinite(diskIrradiance({1e9, 1e-3, 1.0}, 0))) << "r / h = 1e12";
}

// ---------------------------------------------------------------- Task 26.3

// Guards against: 1 - cos theta_max = 1 - sqrt(1 - s^2) as a subtraction in the cone's solid
// angle, which for a light of radius 1e-6 h is off by about 1e-4 (relative). Below the centre
// of so small a light every sample is the same to about 1e-12 (relative: the cone and the disk's
// cap differ by O(s^2)), so both estimates must be within 1e-9 of the closed form, where a
// z-test would only see the rounding. Off the axis, points on the disk differ to first order in
// r / d: the estimate by area is within 1e-6 there, and the one by solid angle, which now
// misses the tilted disk with some of its directions, within its error bars.
TEST(Extremes, Task3_TinyLightEstimatesAgreeWithTheClosedForm) {
    const DiskLight tiny{1e-6, 1.0, 1.0};
    const double want = diskIrradiance(tiny, 0);
    cg::Rng rng(265);
    const double byArea = estimateIrradianceArea(tiny, {0, 0, 0}, 1000, rng).mean();
    const double byCone = estimateIrradianceSolidAngle(tiny, {0, 0, 0}, 1000, rng).mean();
    EXPECT_NEAR(byArea / want, 1.0, 1e-9) << "by area, below the centre: " << byArea;
    EXPECT_NEAR(byCone / want, 1.0, 1e-9)
        << "by solid angle, below the centre: " << byCone << " W/m^2 against " << want
        << ": cancellation in 1 - cos theta_max; with s = r / D it is s^2 / (1 + sqrt(1 - "
           "s^2)) (§26.6.4)";
    const double off = diskIrradiance(tiny, 0.5);
    EXPECT_NEAR(estimateIrradianceArea(tiny, {0.5, 0, 0}, 1000, rng).mean() / off, 1.0, 1e-6)
        << "by area, 0.5 h off the axis";
    expectUnbiased(estimateIrradianceSolidAngle(tiny, {0.5, 0, 0}, 20000, rng), off,
                   "by solid angle, 0.5 h off the axis (§26.6.4)",
                   "by solid angle, 0.5 h off the axis (§26.6.4)");
}

// Guards against: a NaN when the receiver is inside the sphere that bounds the disk (D <= r:
// sqrt(1 - s^2) of a negative number), where the cone must become the hemisphere. And shows
// where area sampling fails: under a light of radius 1e6 h, 1e4 points by area almost all land
// far away, and the estimate, with error bars that look fine, misses nearly all of E; the
// directions still find it.
TEST(Extremes, Task3_HugeLightNeedsSolidAngleSampling) {
    const DiskLight big{2.0, 1.0, 1.0};
    cg::Rng rng(266);
    expectUnbiased(estimateIrradianceSolidAngle(big, {0.5, 0, 0}, 20000, rng),
                   diskIrradiance(big, 0.5),
                   "inside the disk's bounding sphere (D <= r) the cone is the hemisphere above "
                   "the receiver, solid angle 2 pi (§26.6.4)",
                   "inside the disk's bounding sphere (D <= r) the cone is the hemisphere above "
                   "the receiver, solid angle 2 pi (§26.6.4)");
    const DiskLight huge{1e6, 1.0, 1.0};
    const double exact = diskIrradiance(huge, 0);
    expectUnbiased(estimateIrradianceSolidAngle(huge, {0, 0, 0}, 20000, rng), exact,
                   "under a huge light, the hemisphere's directions (§26.6.4)",
                   "under a huge light, the hemisphere's directions (§26.6.4)");
    const cg::RunningStats byArea = estimateIrradianceArea(huge, {0, 0, 0}, 10000, rng);
    EXPECT_LT(byArea.mean(), 0.5 * exact)
        << "1e4 points by area on a disk of radius 1e6 h: only about 1e-8 of them fall within "
           "10 h of the receiver, which is where the light comes from";
}

// ---------------------------------------------------------------- Task 26.4

// Guards against: 0 / 0 or a reflectance below 1 at grazing incidence. At cos theta = 0, r_s =
// r_p = -1 from either side: everything is reflected; Schlick's (1 - 0)^5 gives 1 too.
TEST(Extremes, Task4_GrazingIncidenceReflectsEverything) {
    const Reflectance r = fresnel(0, 1, 1.5);
    EXPECT_DOUBLE_EQ(r.s, 1.0) << "at grazing incidence (cos = 0) R_s = 1 (§26.5)";
    EXPECT_DOUBLE_EQ(r.p, 1.0) << "at grazing incidence (cos = 0) R_p = 1 (§26.5)";
    EXPECT_DOUBLE_EQ(schlick(0, 1, 1.5), 1.0) << "(1 - cos)^5 = 1 at cos = 0 (§26.5.1)";
    EXPECT_GT(fresnelUnpolarized(1e-6, 1, 1.5), 0.999) << "1e-6 from grazing";
}

// Guards against: a NaN past the critical angle (sqrt of 1 - sin^2 theta_t < 0), and a value
// below 1 exactly at it. From glass (1.5) into air, sin theta_c = 1 / 1.5: at theta_c both
// reflectances are 1 (to rounding of cos theta_c), and past it exactly 1.
TEST(Extremes, Task4_TotalInternalReflection) {
    const double cosCritical = std::sqrt(1 - 1 / 2.25);
    const Reflectance at = fresnel(cosCritical, 1.5, 1);
    ASSERT_TRUE(std::isfinite(at.s) && std::isfinite(at.p))
        << "at the critical angle: (" << at.s << ", " << at.p
        << "): NaN from the square root of 1 - sin^2 theta_t; when sin^2 theta_t >= 1 there is "
           "no refracted ray, and R = 1 (§26.5)";
    EXPECT_NEAR(at.s, 1.0, 1e-6) << "at the critical angle (§26.5)";
    EXPECT_NEAR(at.p, 1.0, 1e-6) << "at the critical angle (§26.5)";
    for (double degrees : {45.0, 60.0, 89.9, 90.0}) {
        const double c = std::cos(degrees * M_PI / 180);
        const Reflectance past = fresnel(c, 1.5, 1);
        EXPECT_EQ(past.s, 1.0) << degrees << " degrees from inside glass: got " << past.s
                               << ": a NaN or a reflectance below 1 past the critical angle "
                                  "(total internal reflection, §26.5)";
        EXPECT_EQ(past.p, 1.0) << degrees << " degrees from inside glass (§26.5)";
        EXPECT_EQ(fresnelUnpolarized(c, 1.5, 1), 1.0) << degrees << " degrees (§26.5.1)";
        EXPECT_EQ(schlick(c, 1.5, 1), 1.0)
            << degrees << " degrees: Schlick is 1 under total internal reflection (§26.5.1)";
    }
}

// Guards against: a reflection where there is no interface. Equal indices reflect nothing at
// any angle (Schlick's approximation does not know that: with R0 = 0 it still gives
// (1 - cos theta)^5, which is why it is checked here only at normal incidence).
TEST(Extremes, Task4_EqualIndicesReflectNothing) {
    for (double c : {1.0, 0.5, 0.01})
        EXPECT_NEAR(fresnelUnpolarized(c, 1.33, 1.33), 0.0, 1e-15)
            << "cos " << c << ": no interface, no reflection (§26.5)";
    EXPECT_NEAR(schlick(1, 1.33, 1.33), 0.0, 1e-15) << "R0 = 0 (§26.5.1)";
}

// ---------------------------------------------------------------- bad input

TEST(BadInput, Task1_DiskAtNoDistance) {
    expectRefused([] { diskSolidAngle(1, 0); }, "distance", "a disk at distance 0");
    expectRefused([] { diskSolidAngle(1, -2); }, "distance", "a negative distance");
    expectRefused([] { diskSolidAngle(-1, 1); }, "radius", "a negative radius");
}

TEST(BadInput, Task4_IndexNotPositive) {
    expectRefused([] { fresnel(0.5, 0, 1.5); }, "refractive index", "eta_i = 0");
    expectRefused([] { fresnel(0.5, 1, -1.5); }, "refractive index", "eta_t < 0");
    expectRefused([] { fresnel(0.5, std::nan(""), 1.5); }, "refractive index", "eta_i NaN");
}
