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
    if (!(radiusM >= 0)) throw cg::InputError("diskSolidAngle: the radius must be >= 0 m");
    if (!(distanceM > 0)) throw cg::InputError("diskSolidAngle: the distance must be > 0 m");
    const double hyp = std::hypot(distanceM, radiusM); // m
    // (r / hyp) (r / (hyp + d)): r^2 / (hyp (hyp + d)) without forming r^2 (no overflow)
    return 2.0 * M_PI * (radiusM / hyp) * (radiusM / (hyp + distanceM));
}

// Task 26.1 (§26.6.4): Van Oosterom and Strackee. atan2 of the two sides keeps the angle right
// when the denominator is 0 or negative (a triangle that covers more than a hemisphere's half).
double triangleSolidAngle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    const double la = glm::length(a), lb = glm::length(b), lc = glm::length(c); // m
    const double numerator = std::abs(glm::dot(a, glm::cross(b, c)));
    const double denominator =
        la * lb * lc + glm::dot(a, b) * lc + glm::dot(a, c) * lb + glm::dot(b, c) * la;
    return 2.0 * std::atan2(numerator, denominator);
}

// Task 26.2 (§26.7.2, §26.7.4): y^2 - x^2 = 4 r^2 h^2, so 1 - x / y = 4 r^2 h^2 / (y (y + x)),
// which has no subtraction when x >= 0; when x < 0, 1 - x / y is a sum and is fine as it is.
double diskIrradiance(const DiskLight& light, double offsetM) {
    const double r = light.radiusM, h = light.heightM, a = std::abs(offsetM); // m
    const double x = a * a + h * h - r * r;                                   // m^2
    const double y = std::sqrt(((a - r) * (a - r) + h * h) * ((a + r) * (a + r) + h * h));
    const double oneMinus = x >= 0 ? 4.0 * r * r * h * h / (y * (y + x)) : 1.0 - x / y;
    return 0.5 * M_PI * light.radiance * oneMinus; // W/m^2
}

// Task 26.3 (§26.6.5): d omega = cos(theta_light) dA / distance^2, so p_omega = p_A d^2 / cos.
double areaToSolidAnglePdf(double pdfArea, double distanceM, double cosAtLight) {
    return pdfArea * distanceM * distanceM / cosAtLight; // 1/sr
}

// Task 26.3 (§26.7.4): points uniform by area, p_A = 1 / (pi r^2); the light faces -z, so the
// cosine at the light is the direction's z over its length, as at the receiver.
cg::RunningStats estimateIrradianceArea(const DiskLight& light, const glm::dvec3& receiver, int n,
                                        cg::Rng& rng) {
    const double pdfArea = 1.0 / (M_PI * light.radiusM * light.radiusM); // 1/m^2
    cg::RunningStats stats;
    for (int i = 0; i < n; ++i) {
        const double rho = light.radiusM * std::sqrt(rng.uniformDouble()); // m
        const double phi = 2.0 * M_PI * rng.uniformDouble();
        const glm::dvec3 onLight(rho * std::cos(phi), rho * std::sin(phi), light.heightM);
        const glm::dvec3 w = onLight - receiver; // m
        const double distance = glm::length(w);  // m
        const double cosReceiver = w.z / distance, cosLight = w.z / distance;
        if (cosReceiver <= 0) {
            stats.add(0.0);
            continue;
        }
        const double pdf = areaToSolidAnglePdf(pdfArea, distance, cosLight); // 1/sr
        stats.add(light.radiance * cosReceiver / pdf);                       // W/m^2
    }
    return stats;
}

// Task 26.3 (§26.6.4, §26.7.4): 1 - cos theta_max = s^2 / (1 + sqrt(1 - s^2)), s = r / D, with
// no cancellation for a tiny light; sin theta = sqrt(t (2 - t)) keeps its digits near the axis.
cg::RunningStats estimateIrradianceSolidAngle(const DiskLight& light, const glm::dvec3& receiver,
                                              int n, cg::Rng& rng) {
    const glm::dvec3 centre(0.0, 0.0, light.heightM);
    const double distance = glm::length(centre - receiver); // m
    glm::dvec3 axis(0.0, 0.0, 1.0);
    double oneMinusCosMax = 1.0; // the hemisphere
    if (distance > light.radiusM) {
        axis = (centre - receiver) / distance;
        const double s = light.radiusM / distance;
        oneMinusCosMax = s * s / (1.0 + std::sqrt((1.0 - s) * (1.0 + s)));
    }
    const double coneSolidAngle = 2.0 * M_PI * oneMinusCosMax; // sr
    glm::dvec3 b1, b2;
    orthonormalBasis(axis, b1, b2);
    cg::RunningStats stats;
    for (int i = 0; i < n; ++i) {
        const double t = rng.uniformDouble() * oneMinusCosMax;
        const double phi = 2.0 * M_PI * rng.uniformDouble();
        const double sinTheta = std::sqrt(t * (2.0 - t));
        const glm::dvec3 w = (1.0 - t) * axis + sinTheta * (std::cos(phi) * b1 + std::sin(phi) * b2);
        double sample = 0.0;
        if (w.z > 0) {
            const glm::dvec3 hit = receiver + ((light.heightM - receiver.z) / w.z) * w; // m
            if (hit.x * hit.x + hit.y * hit.y <= light.radiusM * light.radiusM)
                sample = light.radiance * w.z * coneSolidAngle; // W/m^2
        }
        stats.add(sample);
    }
    return stats;
}

// Task 26.4 (§26.5): Snell, eta_i sin theta_i = eta_t sin theta_t; then
// r_s = (eta_i cos_i - eta_t cos_t) / (eta_i cos_i + eta_t cos_t) and
// r_p = (eta_t cos_i - eta_i cos_t) / (eta_t cos_i + eta_i cos_t), each reflectance the square.
Reflectance fresnel(double cosThetaI, double etaI, double etaT) {
    if (!(etaI > 0 && etaT > 0))
        throw cg::InputError("fresnel: a refractive index must be > 0");
    const double cosI = std::clamp(cosThetaI, 0.0, 1.0);
    const double ratio = etaI / etaT;
    const double sin2T = ratio * ratio * (1.0 - cosI) * (1.0 + cosI);
    if (sin2T >= 1.0) return {1.0, 1.0}; // total internal reflection: no refracted ray
    const double cosT = std::sqrt((1.0 - sin2T));
    const double rs = (etaI * cosI - etaT * cosT) / (etaI * cosI + etaT * cosT);
    const double rp = (etaT * cosI - etaI * cosT) / (etaT * cosI + etaI * cosT);
    return {rs * rs, rp * rp};
}

// Task 26.4 (§26.5.1): unpolarized light is half s and half p.
double fresnelUnpolarized(double cosThetaI, double etaI, double etaT) {
    const Reflectance r = fresnel(cosThetaI, etaI, etaT);
    return 0.5 * (r.s + r.p);
}

// Task 26.4 (§26.5.1): R0 = ((eta_i - eta_t) / (eta_i + eta_t))^2; inside the denser medium
// the cosine is that of the refracted angle, and past the critical angle the answer is 1.
double schlick(double cosThetaI, double etaI, double etaT) {
    const double r0 = (etaI - etaT) / (etaI + etaT);
    double cosine = std::clamp(cosThetaI, 0.0, 1.0);
    if (etaI > etaT) {
        const double ratio = etaI / etaT;
        const double sin2T = ratio * ratio * (1.0 - cosine) * (1.0 + cosine);
        if (sin2T >= 1.0) return 1.0;
        cosine = std::sqrt(1.0 - sin2T);
    }
    const double m = 1.0 - cosine;
    return r0 * r0 + (1.0 - r0 * r0) * m * m * m * m * m;
}

} // namespace rad
