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
    const glm::dvec3 toLamp = lampM - pointM;                            // m
    const double d = std::max(glm::length(toLamp), kMinDistanceM);       // m
    const double cosTheta = std::max(0.0, glm::dot(normal, toLamp)) / d; // 0 behind the surface
    return lampPowerW / (4 * std::numbers::pi * d * d) * cosTheta;
}

// Task 01.2 (§1.13.2): a Lambertian surface's radiance is the same in every direction; over
// the hemisphere it sums to the reflected power, albedo times E, once divided by π.
double lambertianRadiance(double irradianceWm2, double albedo) {
    return albedo * irradianceWm2 / std::numbers::pi;
}

// Task 01.3 (§1.5.1): E = h c / λ, with λ in metres.
double photonEnergyJ(double wavelengthNm) {
    return kPlanckJs * kLightSpeedMps / (wavelengthNm * 1e-9);
}

// Task 01.3: Σ P(λ) / (h c / λ) Δλ over the spectrum's grid.
double photonRate(const cg::Spectrum& spectralPowerWPerNm) {
    std::vector<double> perPhoton(spectralPowerWPerNm.grid.count);
    for (std::size_t i = 0; i < perPhoton.size(); ++i)
        perPhoton[i] = 1 / photonEnergyJ(spectralPowerWPerNm.grid.nm(i));
    return cg::integrate(spectralPowerWPerNm,
                         cg::Spectrum(spectralPowerWPerNm.grid, std::move(perPhoton)));
}

// Task 01.3: the eye's response: 683 lm/W times Σ P ȳ Δλ on the observer's grid.
double luminousFluxLm(const cg::Spectrum& spectralPowerWPerNm,
                      const cg::ColourMatchingFunctions& observer) {
    const cg::Spectrum p = spectralPowerWPerNm.resampled(observer.yBar.grid);
    return kLumensPerWatt * cg::integrate(p, observer.yBar);
}

// Task 01.3: radiance is power per area per solid angle: L A Ω.
double pixelPowerW(double radiance, double apertureM2, double pixelSr) {
    return radiance * apertureM2 * pixelSr;
}

// Task 01.4 (§1.3): the cosine as in Task 01.1, the attenuation instead of 1 / (4π d^2).
double conventionalShade(const Attenuation& attenuation, const glm::dvec3& lampM,
                         const glm::dvec3& pointM, const glm::dvec3& normal, double albedo) {
    const glm::dvec3 toLamp = lampM - pointM;
    const double d = std::max(glm::length(toLamp), kMinDistanceM);
    const double cosTheta = std::max(0.0, glm::dot(normal, toLamp)) / d;
    const double falloff =
        1 / (attenuation.constant + attenuation.linear * d + attenuation.quadratic * d * d);
    return albedo * cosTheta * falloff;
}

// Task 01.5 (§1.13.7): a uniform point on the disk (radius √u R, angle 2π v); each sample
// carries L cosθ_lamp cosθ_point / r^2, and the mean times the area estimates E.
double diskIrradianceEstimate(const DiskLamp& lamp, const glm::dvec3& pointM,
                              const glm::dvec3& normal, int samples, uint64_t seed) {
    cg::Rng rng(seed);
    const double area = std::numbers::pi * lamp.radiusM * lamp.radiusM; // m^2
    double sum = 0;
    for (int i = 0; i < samples; ++i) {
        const double r = lamp.radiusM * std::sqrt(rng.uniformDouble());
        const double phi = 2 * std::numbers::pi * rng.uniformDouble();
        const glm::dvec3 y = lamp.centreM + glm::dvec3(r * std::cos(phi), 0, r * std::sin(phi));
        const glm::dvec3 toLamp = y - pointM;
        const double d2 = std::max(glm::dot(toLamp, toLamp), kMinDistanceM * kMinDistanceM);
        const double d = std::sqrt(d2);
        const double cosPoint = std::max(0.0, glm::dot(normal, toLamp)) / d;
        const double cosLamp = std::max(0.0, toLamp.y) / d; // the disk faces -y
        sum += lamp.radiance * cosLamp * cosPoint / d2;
    }
    return samples > 0 ? sum / samples * area : 0;
}

} // namespace light
