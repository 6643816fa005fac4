// Lab 01-first-light: the lamp over the table (§1.3, §1.5.1, §1.13.1). A 100 W point lamp hangs
// over a grey Lambertian table; the functions here carry its light, in physical units, from the
// lamp to the table, to one pixel of a camera, and into photons per second. Every quantity names
// its unit: W, m, sr, nm, W/m^2 (irradiance), W/(m^2 sr) (radiance), lm, photons/s.
#pragma once
#include "cg/spectrum.h"

#include <cstdint>
#include <glm/vec3.hpp>

namespace light {

// The closest a point may be to the point lamp in Task 01.1: below it the inverse-square law
// is held at this distance, so the irradiance never exceeds Φ / (4π (1 mm)^2), about
// 8·10^6 W/m^2 for 100 W, instead of growing without bound as the lamp touches the table.
constexpr double kMinDistanceM = 1e-3; // m

// Physical constants (CODATA, exact in the SI since 2019).
constexpr double kPlanckJs = 6.62607015e-34;   // h, J s
constexpr double kLightSpeedMps = 299792458.0; // c, m/s
constexpr double kLumensPerWatt = 683.0;       // K_m, lm/W at 555 nm (540 THz)

// Task 01.1 (§1.3, §1.13.1): the irradiance, W/m^2, that a point lamp of `lampPowerW` watts,
// radiating equally in all directions from `lampM`, gives a surface at `pointM` whose unit
// normal is `normal`. 0 when the lamp is behind the surface; capped at kMinDistanceM.
double irradiance(double lampPowerW, const glm::dvec3& lampM, const glm::dvec3& pointM,
                  const glm::dvec3& normal);

// Task 01.2 (§1.13.2): the radiance, W/(m^2 sr), that a Lambertian surface of reflectance
// `albedo` (in [0, 1]) sends in every direction when `irradianceWm2` falls on it.
double lambertianRadiance(double irradianceWm2, double albedo);

// Task 01.3 (§1.5.1): one photon's energy, J, at `wavelengthNm`.
double photonEnergyJ(double wavelengthNm);
// Task 01.3: photons per second in a light of spectral power `spectralPowerWPerNm` (W/nm on
// its grid): each wavelength's watts divided by its photon's energy, summed as cg::integrate.
double photonRate(const cg::Spectrum& spectralPowerWPerNm);
// Task 01.3: the same light's luminous flux, lm: 683 lm/W times its integral against ȳ.
double luminousFluxLm(const cg::Spectrum& spectralPowerWPerNm,
                      const cg::ColourMatchingFunctions& observer);
// Task 01.3: the power, W, reaching one pixel that sees a surface of radiance `radiance`
// straight on through an aperture of area `apertureM2`, the pixel covering `pixelSr`
// steradians (small angles: L A Ω).
double pixelPowerW(double radiance, double apertureM2, double pixelSr);

// The "conventional" falloff of §1.3: 1 / (constant + linear d + quadratic d^2).
struct Attenuation {
    double constant = 1.0;   // dimensionless
    double linear = 0.7;     // 1/m
    double quadratic = 0.05; // 1/m^2
};
// Task 01.4 (§1.3): the conventional package's shade of the table, a display value in [0, ∞):
// albedo times the cosine at the point times the attenuation at the lamp's distance, with no
// inverse-square law and no watts. Same cosine and cap conventions as Task 01.1.
double conventionalShade(const Attenuation& attenuation, const glm::dvec3& lampM,
                         const glm::dvec3& pointM, const glm::dvec3& normal, double albedo);

// A lamp of finite size: a disk of radius `radiusM` centred at `centreM`, facing straight down
// (-y), emitting `radiance` W/(m^2 sr) from every point into the half-space below it.
struct DiskLamp {
    glm::dvec3 centreM{0.0, 1.0, 0.0}; // m
    double radiusM = 0.1;              // m, > 0
    double radiance = 0;               // W/(m^2 sr)
};
// Task 01.5 (§1.13.7): the disk's irradiance at `pointM` (normal `normal`), W/m^2, estimated
// from `samples` points chosen uniformly on the disk's area: the mean of
// L cosθ_lamp cosθ_point / r^2 times the disk's area. cg::Rng(seed) draws the points.
double diskIrradianceEstimate(const DiskLamp& lamp, const glm::dvec3& pointM,
                              const glm::dvec3& normal, int samples, uint64_t seed);

} // namespace light
