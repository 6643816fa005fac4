// Lab 27-brdfs: your file. Book chapter 27, "Materials and Scattering" (§27.3-27.8).
//
// Tasks, in order (handouts/27-brdfs.md has the details, the pictures and the extremes):
//   27.1 lambertian, sampleUniform, uniformPdf,        the Lambertian BRDF; uniform and
//        sampleCosine, cosinePdf                       cosine-weighted directions
//   27.2 phong, samplePhong, phongPdf,                 normalized Phong and Blinn-Phong, and
//        blinnPhong, sampleBlinnPhong, blinnPhongPdf   their lobes sampled
//   27.3 ggxD, smithG1, cookTorrance, sampleGgx, ggxPdf    Cook-Torrance with GGX and Smith
//   27.4 orenNayar                                     rough diffuse reflection
//
// Every function returns 0 (f and pdf) for a direction at or below the surface, and a finite
// value at grazing angles. Each CG_TODO throws "not implemented" until you replace it.
#include "brdfs.h"

#include <algorithm>
#include <cmath>

namespace brdf {

namespace {
constexpr double kPi = 3.14159265358979323846;
} // namespace

// Task 27.1 (§27.5.2): albedo / pi above the surface (both directions), 0 otherwise.
double lambertian(double albedo, const glm::dvec3& wi, const glm::dvec3& wo) {
    if (wi.z <= 0 || wo.z <= 0) return 0.0;
    return albedo / kPi;
}

// Task 27.1 (§27.5.5): z = u.x, phi = 2 pi u.y, on the unit sphere.
glm::dvec3 sampleUniform(glm::dvec2 u) {
    const double z = u.x;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = 2 * kPi * u.y;
    return {r * std::cos(phi), r * std::sin(phi), z};
}

// Task 27.1: 1 / (2 pi) above the surface.
double uniformPdf(const glm::dvec3& wi) {
    return wi.z > 0 ? 1.0 / (2 * kPi) : 0.0;
}

// Task 27.1 (§27.5.5): Malley's method, a uniform point of the disk lifted to the hemisphere.
glm::dvec3 sampleCosine(glm::dvec2 u) {
    const double r = std::sqrt(u.x);
    const double phi = 2 * kPi * u.y;
    return {r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0, 1.0 - u.x))};
}

// Task 27.1: cos(theta) / pi above the surface.
double cosinePdf(const glm::dvec3& wi) {
    return wi.z > 0 ? wi.z / kPi : 0.0;
}

// Task 27.2 (§27.5.3): (n + 2) / (2 pi) max(0, wi . r)^n, r the mirror direction of wo.
double phong(double n, const glm::dvec3& wi, const glm::dvec3& wo) {
    if (wi.z <= 0 || wo.z <= 0) return 0.0;
    const double c = std::max(0.0, glm::dot(wi, mirror(wo)));
    return (n + 2) / (2 * kPi) * std::pow(c, n);
}

// Task 27.2 (§27.5.5): cos(alpha) = u.x^(1 / (n + 1)) about r = mirror(wo).
glm::dvec3 samplePhong(double n, const glm::dvec3& wo, glm::dvec2 u) {
    const double cosAlpha = std::pow(u.x, 1.0 / (n + 1));
    return frameAbout(mirror(wo)).toWorld(cosAlpha, 2 * kPi * u.y);
}

// Task 27.2: (n + 1) / (2 pi) cos^n(alpha) above the surface.
double phongPdf(double n, const glm::dvec3& wo, const glm::dvec3& wi) {
    if (wi.z <= 0 || wo.z <= 0) return 0.0;
    const double c = std::max(0.0, glm::dot(wi, mirror(wo)));
    return (n + 1) / (2 * kPi) * std::pow(c, n);
}

// Task 27.2 (§27.5.3): (n + 2) (n + 4) / (8 pi (2^(-n/2) + n)) (n . h)^n.
double blinnPhong(double n, const glm::dvec3& wi, const glm::dvec3& wo) {
    if (wi.z <= 0 || wo.z <= 0) return 0.0;
    const glm::dvec3 h = glm::normalize(wi + wo);
    const double norm = (n + 2) * (n + 4) / (8 * kPi * (std::exp2(-n / 2) + n));
    return norm * std::pow(std::max(0.0, h.z), n);
}

// Task 27.2 (§27.5.5): h about the normal with density (n + 1) / (2 pi) cos^n, wo reflected.
glm::dvec3 sampleBlinnPhong(double n, const glm::dvec3& wo, glm::dvec2 u) {
    const double cosH = std::pow(u.x, 1.0 / (n + 1));
    const glm::dvec3 h = frameAbout({0, 0, 1}).toWorld(cosH, 2 * kPi * u.y);
    return 2 * glm::dot(wo, h) * h - wo;
}

// Task 27.2: the half vector's density over 4 wo . h (the Jacobian of reflection).
double blinnPhongPdf(double n, const glm::dvec3& wo, const glm::dvec3& wi) {
    if (wi.z <= 0 || wo.z <= 0) return 0.0;
    const glm::dvec3 h = glm::normalize(wi + wo);
    const double woh = glm::dot(wo, h);
    if (woh <= 0) return 0.0;
    return (n + 1) / (2 * kPi) * std::pow(std::max(0.0, h.z), n) / (4 * woh);
}

// Task 27.3 (§27.8.3): alpha^2 / (pi cos^4 (alpha^2 + tan^2)^2), written as alpha^2 / (pi
// (cos^2 (alpha^2 - 1) + 1)^2), which stays finite at every angle.
double ggxD(double alpha, const glm::dvec3& h) {
    if (h.z <= 0) return 0.0;
    const double a2 = alpha * alpha;
    const double d = h.z * h.z * (a2 - 1) + 1;
    return a2 / (kPi * d * d);
}

// Task 27.3 (§27.8.2): 2 / (1 + sqrt(1 + alpha^2 tan^2)), with alpha^2 tan^2 = alpha^2 (1 -
// cos^2) / cos^2, so that 2 cos / (cos + sqrt(cos^2 + alpha^2 (1 - cos^2))) has no division by 0.
double smithG1(double alpha, const glm::dvec3& w) {
    if (w.z <= 0) return 0.0;
    const double c2 = w.z * w.z;
    return 2 * w.z / (w.z + std::sqrt(c2 + alpha * alpha * (1 - c2)));
}

// Task 27.3 (§27.8.1-27.8.3): D G F / (4 cos_i cos_o).
double cookTorrance(double alpha, double f0, const glm::dvec3& wi, const glm::dvec3& wo) {
    if (wi.z <= 0 || wo.z <= 0) return 0.0;
    const glm::dvec3 h = glm::normalize(wi + wo);
    const double c = std::clamp(glm::dot(wo, h), 0.0, 1.0);
    const double fresnel = f0 + (1 - f0) * std::pow(1 - c, 5);
    return ggxD(alpha, h) * smithG1(alpha, wi) * smithG1(alpha, wo) * fresnel / (4 * wi.z * wo.z);
}

// Task 27.3 (§27.5.5): cos^2 = 1 / (1 + tan^2), tan^2 = alpha^2 u / (1 - u).
glm::dvec3 sampleGgx(double alpha, const glm::dvec3& wo, glm::dvec2 u) {
    const double tan2 = alpha * alpha * u.x / (1 - u.x);
    const double cosH = 1 / std::sqrt(1 + tan2);
    const glm::dvec3 h = frameAbout({0, 0, 1}).toWorld(cosH, 2 * kPi * u.y);
    return 2 * glm::dot(wo, h) * h - wo;
}

// Task 27.3: D(h) cos(theta_h) / (4 wo . h).
double ggxPdf(double alpha, const glm::dvec3& wo, const glm::dvec3& wi) {
    if (wi.z <= 0 || wo.z <= 0) return 0.0;
    const glm::dvec3 h = glm::normalize(wi + wo);
    const double woh = glm::dot(wo, h);
    if (woh <= 0) return 0.0;
    return ggxD(alpha, h) * h.z / (4 * woh);
}

// Task 27.4 (§27.8.4): Fujii's constants; s from the dot product, t the larger cosine where the
// directions face the same way (s > 0), so that s / t stays at most 1.
double orenNayar(double albedo, double sigma, const glm::dvec3& wi, const glm::dvec3& wo) {
    if (wi.z <= 0 || wo.z <= 0) return 0.0;
    const double A = 1 / (kPi + (kPi / 2 - 2.0 / 3) * sigma);
    const double B = sigma * A;
    const double s = glm::dot(wi, wo) - wi.z * wo.z;
    const double t = s > 0 ? std::max(wi.z, wo.z) : 1.0;
    return albedo * (A + B * s / t);
}

} // namespace brdf
