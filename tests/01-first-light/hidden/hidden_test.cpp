// Hidden variants of lab 01-first-light (instructor only: left out of the student release).
// Other powers, heights, normals, wavelengths and lamps than the visible tests use, so that a
// submission that special-cases the visible cases loses these points.
#include "../support.h"

using namespace light;
using namespace ftest;

// A 60 W lamp 0.4 m up, lighting a tilted surface (normal 30 degrees from +y toward +x) at
// (0.3, 0, -0.2): E = Φ max(0, n · w) / (4π d^3), w = lamp - point, worked here by components.
TEST(Hidden, Task1_TiltedSurfaceOtherLamp) {
    const glm::dvec3 n(std::sin(kPi / 6), std::cos(kPi / 6), 0.0);
    const double wx = -0.3, wy = 0.4, wz = 0.2;
    const double d = std::sqrt(wx * wx + wy * wy + wz * wz);
    const double want = 60 * (n.x * wx + n.y * wy) / (4 * kPi * d * d * d);
    EXPECT_LT(relErr(irradiance(60, {0, 0.4, 0}, {0.3, 0, -0.2}, n), want), 1e-12)
        << "a hidden variant: a tilted surface under a 60 W lamp";
}

// 2 W at 450 nm and 3 W at 650 nm (1 nm bands): photons from h c / λ; lumens from ȳ there.
TEST(Hidden, Task3_TwoLines) {
    const cg::WavelengthGrid g = cg::wavelengthGrid(450, 650, 200);
    const cg::Spectrum s(g, {2.0, 3.0});
    const double hc = 6.62607015e-34 * 299792458.0;
    EXPECT_LT(relErr(photonRate(s) / 200, (2 * 450e-9 + 3 * 650e-9) / hc), 1e-9)
        << "a hidden variant: two lines (cg::integrate multiplies by the 200 nm step)";
    const cg::ColourMatchingFunctions& cmf = cg::cie1931();
    const double lm =
        luminousFluxLm(cg::Spectrum(cg::wavelengthGrid(450, 451, 1), {2.0, 0.0}), cmf);
    EXPECT_NEAR(lm, 683 * 2 * cmf.yBar.at(450), 1e-9) << "a hidden variant: 2 W at 450 nm";
}

// A lower, brighter lamp: the physical picture at 0.5 m and 40 W, against its own reference.
TEST(Hidden, Task2_LowerLampPicture) {
    TableScene scene;
    scene.lampHeightM = 0.5;
    scene.lampPowerW = 40;
    scene.albedo = 0.8;
    cg::testing::expectMatchesReferenceIn(
        CG_LAB_HIDDEN_REF_DIR, "physical_low", renderPhysical(scene, 96, 72),
        "a hidden variant: the lamp at 0.5 m, 40 W, albedo 0.8", cg::testing::labThresholds());
}
