// Lab 01-first-light: the extremes of handouts/01-first-light.md (the lamp almost touching the
// table, grazing points far away, the dark end under 8-bit codes) and bad input. Each test says
// the failure it guards against.
#include "support.h"

using namespace light;
using namespace ftest;

// Guards against: an infinite or NaN irradiance when the lamp touches the table. At 1 mm the
// law still holds exactly (the cap is reached, not passed); at 0.1 mm and at 0 the distance is
// held at 1 mm, so E never exceeds Φ / (4π (1 mm)^2) = 7.9577e6 W/m^2.
TEST(Extremes, Task1_LampAlmostTouchingTheTable) {
    const double cap = 100 / (4 * kPi * kMinDistanceM * kMinDistanceM);
    EXPECT_LT(relErr(irradiance(100, {0, 1e-3, 0}, {0, 0, 0}, kUp), cap), 1e-12)
        << "the lamp 1 mm above: Φ / (4π (1 mm)^2) exactly";
    for (double h : {1e-4, 1e-9, 0.0})
        for (double rho : {0.0, 1e-5, 1e-3}) {
            const double e = irradiance(100, {0, h, 0}, {rho, 0, 0}, kUp);
            EXPECT_TRUE(std::isfinite(e) && e >= 0 && e <= cap * (1 + 1e-12))
                << "lamp " << h << " m above, point " << rho << " m aside: E = " << e
                << "; hold d at kMinDistanceM (1 mm) so E stays below " << cap
                << " W/m^2: no division by zero (§1.3)";
        }
    // Beyond 1 mm the cap must not touch the law.
    EXPECT_LT(relErr(irradiance(100, {0, 2e-3, 0}, {0, 0, 0}, kUp), pointLampE(100, 2e-3, 0)),
              1e-12)
        << "the cap is for d < 1 mm only";
}

// Guards against: a cosine computed from an angle (acos, then cos) or a normal that is not the
// table's, losing the grazing light far away, and against underflow to 0 or a negative value.
// At ρ = 1e3, 1e5 m the irradiance is P h / (4π d^3), tiny but exact to 1e-9.
TEST(Extremes, Task1_GrazingPointsFarAway) {
    for (double rho : {10.0, 1e3, 1e5}) {
        const double e = irradiance(100, {0, 1, 0}, {rho, 0, 0}, kUp);
        EXPECT_GT(e, 0.0) << "ρ = " << rho << " m: still lit, at a grazing angle";
        EXPECT_LT(relErr(e, pointLampE(100, 1, rho)), 1e-9)
            << "ρ = " << rho << " m: E falls as 1/ρ^3 at grazing angles (1/d^2 × cos θ = h/d). "
            << kLawsHint;
    }
}

// Guards against: the dark end of the physical picture lost in 8-bit codes by a floor, an
// ambient term or a clamp in the radiance. At the table's far corner (ρ = 4√2 m, d = √33 m) the
// display value is 0.5 × 1 / 33^1.5 = 0.00264: its linear 8-bit code is 1 of 255 (it stands
// for 0.0039, 49% too bright), its sRGB code 9 (3.6%): LittleCMS's curve decides the sRGB
// code; the radiance must be the formula to 1e-9.
TEST(Extremes, Task2_DarkEndUnder8BitCodes) {
    const TableScene scene;
    const double rho = 4 * std::sqrt(2.0);
    const double value = lambertianRadiance(irradiance(100, {0, 1, 0}, {rho, 0, 0}, kUp), 0.5) /
                         whiteRadiance(scene);
    const double want = 0.5 * pointLampE(100, 1, rho) / kPi / whiteRadiance(scene);
    EXPECT_LT(relErr(value, want), 1e-9) << "the dark end is the formula too: no floor or clamp";
    const int lin = int(std::lround(255 * value)), srgb = lcms().code8(value);
    EXPECT_LE(lin, 3);
    EXPECT_GE(srgb, 8);
    EXPECT_LT(std::fabs(lcms().decode(srgb / 255.0) - value) / value, 0.05)
        << "sRGB codes keep the dark tones to a few percent";
    EXPECT_GT(std::fabs(lin / 255.0 - value) / value, 0.3)
        << "linear codes lose them (the study measures the whole range)";
}

// Guards against: an estimate that is NaN or infinite when a sample lands on the point (the
// disk touching the table) or when no sample can see the point (beside the disk's plane).
TEST(Extremes, Task5_DiskTouchingAndEdgeOn) {
    DiskLamp disk;
    disk.centreM = {0, 0, 0}; // in the table's own plane
    disk.radiusM = 0.2;
    disk.radiance = 1;
    const double e = diskIrradianceEstimate(disk, {0.05, 0, 0}, kUp, 256, 3);
    EXPECT_TRUE(std::isfinite(e) && e >= 0)
        << "disk in the table's plane: E = " << e << "; both cosines are 0, and d is held at 1 mm";
    disk.centreM = {0, 1e-4, 0};
    const double near = diskIrradianceEstimate(disk, {0.0, 0, 0}, kUp, 256, 3);
    EXPECT_TRUE(std::isfinite(near) && near >= 0 && near <= kPi * disk.radiance * 1.5)
        << "disk 0.1 mm above: E = " << near << ", never above about π L (the whole hemisphere)";
}

// ---------------------------------------------------------------- bad input

// Guards against: 0/0 = NaN from an estimate with no samples, or a loop that never ends on a
// negative count. (The driver's flags are checked by tests/01-first-light/bad/.)
TEST(BadInput, Task5_NoSamplesGiveZero) {
    DiskLamp disk;
    disk.radiance = 1;
    for (int n : {0, -5})
        EXPECT_EQ(diskIrradianceEstimate(disk, {0.1, 0, 0}, kUp, n, 3), 0.0)
            << n << " samples: an estimate of 0, not 0/0";
}
