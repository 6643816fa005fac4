// Lab 26-radiometry: your file. Book chapter 26, "Light" (§26.5-26.7).
//
// Tasks, in order (handouts/26-radiometry.md has the details, the pictures and the extremes):
//   26.1 diskSolidAngle, triangleSolidAngle          solid angles, without cancellation
//   26.2 diskIrradiance                              the closed form of a disk light's irradiance
//   26.3 areaToSolidAnglePdf, estimateIrradianceArea,
//        estimateIrradianceSolidAngle                Monte Carlo irradiance, two ways
//   26.4 fresnel, fresnelUnpolarized, schlick        Fresnel's reflectances and Schlick's fit
//
// Each CG_TODO throws "not implemented" until you replace it with your code.
#include "radiometry.h"

#include <algorithm>
#include <cmath>

namespace rad {

// Task 26.1 (§26.6.3, §26.6.4): cos theta = d / sqrt(d^2 + r^2), and 1 - cos theta equals
// r^2 / (sqrt(d^2 + r^2) (sqrt(d^2 + r^2) + d)): multiply by (1 + cos theta) / (1 + cos theta).
double diskSolidAngle(double radiusM, double distanceM) {
    CG_TODO("Task 26.1: the solid angle of a disk, without cancellation");
}

// Task 26.1 (§26.6.4): Van Oosterom and Strackee. atan2 of the two sides keeps the angle right
// when the denominator is 0 or negative (a triangle that covers more than a hemisphere's half).
double triangleSolidAngle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    CG_TODO("Task 26.1: the solid angle of a triangle (Van Oosterom and Strackee)");
}

// Task 26.2 (§26.7.2, §26.7.4): y^2 - x^2 = 4 r^2 h^2, so 1 - x / y = 4 r^2 h^2 / (y (y + x)),
// which has no subtraction when x >= 0; when x < 0, 1 - x / y is a sum and is fine as it is.
double diskIrradiance(const DiskLight& light, double offsetM) {
    CG_TODO("Task 26.2: the closed-form irradiance from a disk light");
}

// Task 26.3 (§26.6.5): d omega = cos(theta_light) dA / distance^2, so p_omega = p_A d^2 / cos.
double areaToSolidAnglePdf(double pdfArea, double distanceM, double cosAtLight) {
    CG_TODO("Task 26.3: a density by area as a density by solid angle");
}

// Task 26.3 (§26.7.4): points uniform by area, p_A = 1 / (pi r^2); the light faces -z, so the
// cosine at the light is the direction's z over its length, as at the receiver.
cg::RunningStats estimateIrradianceArea(const DiskLight& light, const glm::dvec3& receiver, int n,
                                        cg::Rng& rng) {
    CG_TODO("Task 26.3: Monte Carlo irradiance from points uniform by area");
}

// Task 26.3 (§26.6.4, §26.7.4): 1 - cos theta_max = s^2 / (1 + sqrt(1 - s^2)), s = r / D, with
// no cancellation for a tiny light; sin theta = sqrt(t (2 - t)) keeps its digits near the axis.
cg::RunningStats estimateIrradianceSolidAngle(const DiskLight& light, const glm::dvec3& receiver,
                                              int n, cg::Rng& rng) {
    CG_TODO("Task 26.3: Monte Carlo irradiance from directions uniform in a cone");
}

// Task 26.4 (§26.5): Snell, eta_i sin theta_i = eta_t sin theta_t; then
// r_s = (eta_i cos_i - eta_t cos_t) / (eta_i cos_i + eta_t cos_t) and
// r_p = (eta_t cos_i - eta_i cos_t) / (eta_t cos_i + eta_i cos_t), each reflectance the square.
Reflectance fresnel(double cosThetaI, double etaI, double etaT) {
    CG_TODO("Task 26.4: Fresnel's s and p reflectances");
}

// Task 26.4 (§26.5.1): unpolarized light is half s and half p.
double fresnelUnpolarized(double cosThetaI, double etaI, double etaT) {
    CG_TODO("Task 26.4: the unpolarized Fresnel reflectance");
}

// Task 26.4 (§26.5.1): R0 = ((eta_i - eta_t) / (eta_i + eta_t))^2; inside the denser medium
// the cosine is that of the refracted angle, and past the critical angle the answer is 1.
double schlick(double cosThetaI, double etaI, double etaT) {
    CG_TODO("Task 26.4: Schlick's approximation");
}

} // namespace rad
