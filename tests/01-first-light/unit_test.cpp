// Lab 01-first-light: unit and image tests. Test names carry the task ids of
// handouts/01-first-light.md (Task1_ is Task 01.1). Expected values are the closed forms of
// support.h, CODATA's constants, LittleCMS 2's sRGB curve, or worked out in the comments;
// never the solution's output.
#include "support.h"

using namespace light;
using namespace ftest;

// ---------------------------------------------------------------- Task 01.1: irradiance

// The book's lamp: 100 W, 1 m straight above: E = 100 / (4π) = 7.9577 W/m^2.
TEST(Unit, Task1_UnderTheLamp) {
    const double e = irradiance(100, {0, 1, 0}, {0, 0, 0}, kUp);
    EXPECT_NEAR(e, 100 / (4 * kPi), 1e-12) << kLawsHint;
}

// Inverse square: twice as high, a quarter of the irradiance (1/d would give a half).
TEST(Unit, Task1_InverseSquareLaw) {
    const double e1 = irradiance(100, {0, 1, 0}, {0, 0, 0}, kUp);
    const double e2 = irradiance(100, {0, 2, 0}, {0, 0, 0}, kUp);
    EXPECT_NEAR(e2 / e1, 0.25, 1e-12) << "inverse-square law: 1/d^2, not 1/d. " << kLawsHint;
}

// The cosine law: at ρ = 1 m beside a 1 m lamp, d = √2 and cos θ = 1/√2: E = P / (4π 2) / √2.
TEST(Unit, Task1_CosineLaw) {
    for (double rho : {0.25, 1.0, 3.0}) {
        const double e = irradiance(100, {0, 1, 0}, {rho, 0, 0}, kUp);
        EXPECT_LT(relErr(e, pointLampE(100, 1, rho)), 1e-12)
            << "at ρ = " << rho << " m: cosine law missing? " << kLawsHint;
    }
    // A wall (normal +x) 1 m to the lamp's side, at the lamp's height: cos θ = 1, E = P/(4π).
    EXPECT_NEAR(irradiance(100, {0, 1, 0}, {-1, 1, 0}, {1, 0, 0}), 100 / (4 * kPi), 1e-12)
        << "the cosine is between the surface's own normal and the direction to the lamp";
}

TEST(Unit, Task1_LampBehindTheSurfaceGivesNothing) {
    EXPECT_EQ(irradiance(100, {0, -1, 0}, {0, 0, 0}, kUp), 0.0)
        << "a lamp below the table lights none of its top: max(0, cos θ) (§1.13.1)";
    EXPECT_EQ(irradiance(100, {5, 0, 0}, {0, 0, 0}, kUp), 0.0) << "a lamp in the plane: cos θ = 0";
}

// ---------------------------------------------------------------- Task 01.2: radiance

// L = ρ E / π: a 0.5 grey table under 7.9577 W/m^2 has L = 1.2665 W/(m^2 sr); for any E, the
// radiance integrated against cos θ over the hemisphere (π L) gives back ρ E.
TEST(Unit, Task2_LambertianRadiance) {
    const double e = 100 / (4 * kPi);
    EXPECT_NEAR(lambertianRadiance(e, 0.5), 0.5 * e / kPi, 1e-12)
        << "L = ρ E / π: the π is the hemisphere's projected solid angle (§1.13.2)";
    // Riemann check of the π: ∫ L cos θ dω over the hemisphere = π L must equal ρ E.
    const double l = lambertianRadiance(2.0, 0.8);
    double reflected = 0;
    const int n = 2000;
    for (int i = 0; i < n; ++i) {
        const double th = (i + 0.5) * (kPi / 2) / n;
        reflected += l * std::cos(th) * std::sin(th) * 2 * kPi * (kPi / 2) / n;
    }
    EXPECT_NEAR(reflected, 0.8 * 2.0, 1e-5)
        << "the reflected power must be albedo × E: radiance not divided by π? (§1.13.2)";
}

TEST(Unit, Task2_BlackAndWhite) {
    EXPECT_EQ(lambertianRadiance(5, 0), 0.0) << "a black table reflects nothing";
    EXPECT_NEAR(lambertianRadiance(kPi, 1), 1.0, 1e-15) << "white under π W/m^2 has L = 1";
}

// ---------------------------------------------------------------- Task 01.3: photons, lumens

// E = h c / λ: at 550 nm, 6.62607015e-34 × 299792458 / 550e-9 = 3.6117e-19 J (about 2.25 eV).
TEST(Unit, Task3_PhotonEnergy) {
    EXPECT_LT(relErr(photonEnergyJ(550), 3.61171e-19), 1e-5)
        << "h c / λ with h = 6.626e-34 J s (not ħ = h / 2π), c = 2.998e8 m/s and λ in metres "
           "(550 nm = 550e-9 m) (§1.5.1)";
    EXPECT_NEAR(photonEnergyJ(400) / photonEnergyJ(800), 2.0, 1e-12)
        << "energy goes as 1/λ: blue photons carry more";
}

// 1 W at 555 nm alone (a 1 nm band, 1 W/nm): 1 / (h c / 555e-9) = 2.794e18 photons/s.
TEST(Unit, Task3_PhotonRateOfOneWatt) {
    const cg::Spectrum band(cg::wavelengthGrid(555, 555, 1), {1.0});
    EXPECT_LT(relErr(photonRate(band), 555e-9 / (6.62607015e-34 * 299792458.0)), 1e-9)
        << "watts over each photon's energy, summed as cg::integrate (Σ P Δλ / (h c / λ))";
}

// The book's lamp: 100 W with illuminant A's shape over 360-830 nm. Its photons: Σ P λ/(hc)
// Δλ, computed here straight from the tables with λ in metres.
TEST(Unit, Task3_PhotonRateOfTheLamp) {
    const cg::Spectrum lamp = lampSpectrum(100);
    double want = 0;
    for (std::size_t i = 0; i < lamp.grid.count; ++i)
        want += lamp.values[i] * lamp.grid.nm(i) * 1e-9 / (6.62607015e-34 * 299792458.0);
    EXPECT_LT(relErr(photonRate(lamp), want), 1e-9)
        << "each wavelength's watts over that wavelength's photon energy";
    EXPECT_GT(photonRate(lamp), 2.5e20) << "about 3e20 photons/s for 100 W of visible light";
}

// Lumens: 683 Σ P ȳ Δλ. 1 W at 555 nm (ȳ = 1.0000 there... to 2e-4) is 683 lm; the lamp's
// 100 W, integrated here against the CIE table directly.
TEST(Unit, Task3_LumensNotWatts) {
    const cg::ColourMatchingFunctions& cmf = cg::cie1931();
    const cg::Spectrum band(cg::wavelengthGrid(555, 555, 1), {1.0});
    EXPECT_NEAR(luminousFluxLm(band, cmf), 683 * cmf.yBar.at(555), 1e-9)
        << "lumens are 683 lm/W times the integral against ȳ: watts are not lumens (§1.5.1)";
    const cg::Spectrum lamp = lampSpectrum(100);
    double want = 0;
    for (std::size_t i = 0; i < lamp.grid.count; ++i)
        want += 683 * lamp.values[i] * cmf.yBar.at(lamp.grid.nm(i));
    EXPECT_LT(relErr(luminousFluxLm(lamp, cmf), want), 1e-9)
        << "watts are not lumens: resample onto the observer's grid and integrate against ȳ, "
           "times 683 lm/W (§1.5.1)";
    EXPECT_LT(luminousFluxLm(lamp, cmf), 0.5 * 683 * 100)
        << "100 W of a 2848 K spectrum is far fewer than 68300 lm: watts treated as lumens?";
}

// L A Ω: 1.2665 W/(m^2 sr) × π 1e-6 m^2 × 2.5e-7 sr = 9.947e-13 W.
TEST(Unit, Task3_PowerAtAPixel) {
    const double l = 0.5 * 100 / (4 * kPi) / kPi;
    EXPECT_LT(relErr(pixelPowerW(l, kApertureM2, kPixelSr), l * kPi * 1e-6 * 2.5e-7), 1e-12)
        << "radiance is power per area per solid angle: L × A × Ω";
}

// ---------------------------------------------------------------- Task 01.4: conventional

// albedo cos θ / (c + l d + q d^2): at ρ = 1 beside a 1 m lamp, d = √2, cos θ = 1/√2.
TEST(Unit, Task4_ConventionalFalloff) {
    const Attenuation a{1.0, 0.7, 0.05};
    const double d = std::sqrt(2.0);
    const double want = 0.5 / d / (1 + 0.7 * d + 0.05 * 2);
    EXPECT_NEAR(conventionalShade(a, {0, 1, 0}, {1, 0, 0}, kUp, 0.5), want, 1e-12)
        << "albedo × cos θ / (c + l d + q d^2), d the distance to the lamp (§1.3)";
    EXPECT_NEAR(conventionalShade({2.0, 0.0, 0.0}, {0, 3, 0}, {0, 0, 0}, kUp, 1.0), 0.5, 1e-12)
        << "constant attenuation alone: no falloff with distance";
    EXPECT_EQ(conventionalShade(a, {0, -1, 0}, {0, 0, 0}, kUp, 1.0), 0.0)
        << "a lamp behind the surface: max(0, cos θ)";
}

// ---------------------------------------------------------------- Task 01.5: a finite lamp

// The estimator is unbiased: the mean over 64 seeds of 256 samples is within 4 standard errors
// of the closed form of support.h, at points under the disk, beside it, and far out.
TEST(Unit, Task5_DiskMatchesItsClosedForm) {
    DiskLamp disk;
    disk.centreM = {0, 1, 0};
    disk.radiusM = 0.3;
    disk.radiance = 10;
    for (double rho : {0.0, 0.5, 2.0}) {
        const double want = diskE(10, 0.3, 1, rho);
        double sum = 0, sum2 = 0;
        const int seeds = 64;
        for (int s = 1; s <= seeds; ++s) {
            const double e = diskIrradianceEstimate(disk, {rho, 0, 0}, kUp, 256, uint64_t(s));
            sum += e;
            sum2 += e * e;
        }
        const double mean = sum / seeds;
        const double se = std::sqrt(std::max(sum2 / seeds - mean * mean, 0.0) / (seeds - 1));
        EXPECT_LT(std::fabs(mean - want), 4 * se + 1e-12 * want)
            << "at ρ = " << rho << " m: mean " << mean << ", closed form " << want
            << ". Each sample is L cosθ_lamp cosθ_point / r^2 times the disk's area π R^2, "
               "points uniform on the area (radius R √u, not R u) (§1.13.7)";
    }
}

// As the disk shrinks with its intensity straight down L π R^2 held at the point lamp's I, it
// becomes a point whose intensity falls as cos θ_lamp (a Lambertian emitter, not an isotropic
// one): E = I cos θ_lamp cos θ_point / d^2, the point lamp's E times cos θ_lamp = h / d, to
// about the disk's size over d (1e-3).
TEST(Unit, Task5_SmallDiskIsAPointLamp) {
    DiskLamp disk;
    disk.centreM = {0, 1, 0};
    disk.radiusM = 1e-3;
    const double intensity = 100 / (4 * kPi); // W/sr, the point lamp's
    disk.radiance = intensity / (kPi * disk.radiusM * disk.radiusM);
    const double e = diskIrradianceEstimate(disk, {0.3, 0, 0}, kUp, 64, 5);
    EXPECT_LT(relErr(e, pointLampE(100, 1, 0.3) / std::hypot(1.0, 0.3)), 1e-3)
        << "a tiny disk must give I cosθ_lamp cosθ_point / d^2: a cosine missing? (§1.13.7)";
}

TEST(Unit, Task5_SameSeedSameEstimate) {
    DiskLamp disk;
    disk.radiance = 1;
    EXPECT_EQ(diskIrradianceEstimate(disk, {0.2, 0, 0}, kUp, 32, 9),
              diskIrradianceEstimate(disk, {0.2, 0, 0}, kUp, 32, 9))
        << "draw every point from cg::Rng(seed): the same seed must give the same estimate";
}

// ---------------------------------------------------------------- pictures

TEST(Images, Task2_PhysicalPicture) {
    cg::testing::expectMatchesReference("physical", renderPhysical(TableScene{}, 160, 120),
                                        kPhysicalHint);
}

TEST(Images, Task4_ConventionalPicture) {
    cg::testing::expectMatchesReference("conventional", renderConventional(TableScene{}, 160, 120),
                                        kConventionalHint);
}

// Pixel radiance against the analytic formula, in the picture itself: every table pixel's
// value times the white is ρ P h / (4π d^3) / π at the point the pixel sees (found here from
// the picture's camera independently: the pixel centre's ray by GLM's unProject).
TEST(Images, Task2_PixelRadianceIsTheFormula) {
    const TableScene scene;
    const int w = 40, h = 30;
    const cg::Image image = renderPhysical(scene, w, h);
    const cg::Camera cam = scene.camera();
    const glm::dmat4 view = cam.worldToCamera(), proj = cam.cameraToClip(double(w) / h);
    int checked = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const glm::dvec3 win(x + 0.5, h - (y + 0.5), 0.0);
            const glm::dvec3 nearP = glm::unProject(win, view, proj, glm::dvec4(0, 0, w, h));
            const glm::dvec3 dir = glm::normalize(nearP - cam.position);
            if (dir.y >= 0) continue;
            const glm::dvec3 p = cam.position - cam.position.y / dir.y * dir;
            if (std::fabs(p.x) > 3.9 || std::fabs(p.z) > 3.9) continue;
            const double want = scene.albedo * pointLampE(100, 1, std::hypot(p.x, p.z)) / kPi;
            const double got = image.pixel(x, y)[0] * whiteRadiance(scene);
            EXPECT_LT(relErr(got, want), 1e-5)
                << "pixel (" << x << ", " << y << "): radiance " << got << " W/(m^2 sr), "
                << "want ρ Φ cos θ / (4π d^2) / π = " << want << ". " << kPhysicalHint;
            ++checked;
        }
    EXPECT_GT(checked, 500);
}

// The picture's display codes as a PNG stores them, against LittleCMS's sRGB curve: within one
// code at every pixel (the framework encodes through OpenImageIO; LittleCMS is independent).
TEST(Images, Task2_DisplayCodesAreSrgb) {
    const cg::Image image = renderPhysical(TableScene{}, 40, 30);
    const cg::Image encoded = cg::encodeSrgb(image);
    int worst = 0;
    for (std::size_t i = 0; i < image.data.size(); ++i)
        worst = std::max(
            worst, std::abs(int(std::lround(255 * encoded.data[i])) - lcms().code8(image.data[i])));
    EXPECT_LE(worst, 1) << "the physical picture's values must be linear radiance over the "
                           "white, encoded once as sRGB by the display (§1.13.4)";
    EXPECT_EQ(srgbCode8(0.5), lcms().code8(0.5));
}
