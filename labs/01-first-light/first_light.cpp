// Lab 01-first-light: your file. Book chapter 1, "Introduction" (§1.3, §1.5.1, §1.13).
//
// Tasks, in order (handouts/01-first-light.md has the details and the pictures):
//   01.1 irradiance              the inverse-square law and the cosine law, with a cap
//   01.2 lambertianRadiance      what a matte table sends toward the camera
//   01.3 photonEnergyJ           photons per second; lumens from watts; power at one pixel
//   01.4 conventionalShade       the "conventional" falloff that was tuned to look right
//   01.5 diskIrradianceEstimate  a lamp of finite size, by averaging samples on it
//
// Each CG_TODO throws "not implemented" until you replace it with your code.
#include "first_light.h"

#include "cg/rng.h"
#include "cg/todo.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <vector>

namespace light {

// Task 01.1 (§1.3, §1.13.1): the lamp's power spreads over a sphere of area 4π d^2, and a
// surface tilted by θ from the lamp catches cos θ of it. Hold d at kMinDistanceM at least.
double irradiance(double lampPowerW, const glm::dvec3& lampM, const glm::dvec3& pointM,
                  const glm::dvec3& normal) {
    CG_TODO("Task 01.1: Φ / (4π d^2) times cos θ, d held at kMinDistanceM");
}

// Task 01.2 (§1.13.2): a Lambertian surface's radiance is the same in every direction; over
// the hemisphere it sums to the reflected power, albedo times E, once divided by π.
double lambertianRadiance(double irradianceWm2, double albedo) {
    CG_TODO("Task 01.2: albedo times E, over π");
}

// Task 01.3 (§1.5.1): E = h c / λ, with λ in metres.
double photonEnergyJ(double wavelengthNm) {
    CG_TODO("Task 01.3: h c / λ, with λ in metres");
}

// Task 01.3: Σ P(λ) / (h c / λ) Δλ over the spectrum's grid.
double photonRate(const cg::Spectrum& spectralPowerWPerNm) {
    CG_TODO("Task 01.3: each wavelength's watts over its photon's energy, integrated");
}

// Task 01.3: the eye's response: 683 lm/W times Σ P ȳ Δλ on the observer's grid.
double luminousFluxLm(const cg::Spectrum& spectralPowerWPerNm,
                      const cg::ColourMatchingFunctions& observer) {
    CG_TODO("Task 01.3: 683 lm/W times the integral against ȳ");
}

// Task 01.3: radiance is power per area per solid angle: L A Ω.
double pixelPowerW(double radiance, double apertureM2, double pixelSr) {
    CG_TODO("Task 01.3: radiance times area times solid angle");
}

// Task 01.4 (§1.3): the cosine as in Task 01.1, the attenuation instead of 1 / (4π d^2).
double conventionalShade(const Attenuation& attenuation, const glm::dvec3& lampM,
                         const glm::dvec3& pointM, const glm::dvec3& normal, double albedo) {
    CG_TODO("Task 01.4: albedo, the cosine and 1 / (c + l d + q d^2)");
}

// Task 01.5 (§1.13.7): a uniform point on the disk (radius √u R, angle 2π v); each sample
// carries L cosθ_lamp cosθ_point / r^2, and the mean times the area estimates E.
double diskIrradianceEstimate(const DiskLamp& lamp, const glm::dvec3& pointM,
                              const glm::dvec3& normal, int samples, uint64_t seed) {
    CG_TODO("Task 01.5: the mean of L cos cos / r^2 over uniform points, times the area");
}

} // namespace light
