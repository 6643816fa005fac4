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
    CG_TODO("Task 27.1: the Lambertian BRDF, albedo / pi");
}

// Task 27.1 (§27.5.5): z = u.x, phi = 2 pi u.y, on the unit sphere.
glm::dvec3 sampleUniform(glm::dvec2 u) {
    CG_TODO("Task 27.1: a uniform direction on the hemisphere");
}

// Task 27.1: 1 / (2 pi) above the surface.
double uniformPdf(const glm::dvec3& wi) {
    CG_TODO("Task 27.1: the uniform density 1 / (2 pi)");
}

// Task 27.1 (§27.5.5): Malley's method, a uniform point of the disk lifted to the hemisphere.
glm::dvec3 sampleCosine(glm::dvec2 u) {
    CG_TODO("Task 27.1: a cosine-weighted direction");
}

// Task 27.1: cos(theta) / pi above the surface.
double cosinePdf(const glm::dvec3& wi) {
    CG_TODO("Task 27.1: the cosine density cos(theta) / pi");
}

// Task 27.2 (§27.5.3): (n + 2) / (2 pi) max(0, wi . r)^n, r the mirror direction of wo.
double phong(double n, const glm::dvec3& wi, const glm::dvec3& wo) {
    CG_TODO("Task 27.2: the normalized Phong BRDF");
}

// Task 27.2 (§27.5.5): cos(alpha) = u.x^(1 / (n + 1)) about r = mirror(wo).
glm::dvec3 samplePhong(double n, const glm::dvec3& wo, glm::dvec2 u) {
    CG_TODO("Task 27.2: a direction in the Phong lobe");
}

// Task 27.2: (n + 1) / (2 pi) cos^n(alpha) above the surface.
double phongPdf(double n, const glm::dvec3& wo, const glm::dvec3& wi) {
    CG_TODO("Task 27.2: the Phong lobe's density");
}

// Task 27.2 (§27.5.3): (n + 2) (n + 4) / (8 pi (2^(-n/2) + n)) (n . h)^n.
double blinnPhong(double n, const glm::dvec3& wi, const glm::dvec3& wo) {
    CG_TODO("Task 27.2: the normalized Blinn-Phong BRDF");
}

// Task 27.2 (§27.5.5): h about the normal with density (n + 1) / (2 pi) cos^n, wo reflected.
glm::dvec3 sampleBlinnPhong(double n, const glm::dvec3& wo, glm::dvec2 u) {
    CG_TODO("Task 27.2: a Blinn-Phong half vector, reflected");
}

// Task 27.2: the half vector's density over 4 wo . h (the Jacobian of reflection).
double blinnPhongPdf(double n, const glm::dvec3& wo, const glm::dvec3& wi) {
    CG_TODO("Task 27.2: the Blinn-Phong density of wi");
}

// Task 27.3 (§27.8.3): alpha^2 / (pi cos^4 (alpha^2 + tan^2)^2), written as alpha^2 / (pi
// (cos^2 (alpha^2 - 1) + 1)^2), which stays finite at every angle.
double ggxD(double alpha, const glm::dvec3& h) {
    CG_TODO("Task 27.3: the GGX distribution D(h)");
}

// Task 27.3 (§27.8.2): 2 / (1 + sqrt(1 + alpha^2 tan^2)), with alpha^2 tan^2 = alpha^2 (1 -
// cos^2) / cos^2, so that 2 cos / (cos + sqrt(cos^2 + alpha^2 (1 - cos^2))) has no division by 0.
double smithG1(double alpha, const glm::dvec3& w) {
    CG_TODO("Task 27.3: Smith's masking G1 for GGX");
}

// Task 27.3 (§27.8.1-27.8.3): D G F / (4 cos_i cos_o).
double cookTorrance(double alpha, double f0, const glm::dvec3& wi, const glm::dvec3& wo) {
    CG_TODO("Task 27.3: the Cook-Torrance BRDF");
}

// Task 27.3 (§27.5.5): cos^2 = 1 / (1 + tan^2), tan^2 = alpha^2 u / (1 - u).
glm::dvec3 sampleGgx(double alpha, const glm::dvec3& wo, glm::dvec2 u) {
    CG_TODO("Task 27.3: a GGX half vector, reflected");
}

// Task 27.3: D(h) cos(theta_h) / (4 wo . h).
double ggxPdf(double alpha, const glm::dvec3& wo, const glm::dvec3& wi) {
    CG_TODO("Task 27.3: the GGX density of wi");
}

// Task 27.4 (§27.8.4): Fujii's constants; s from the dot product, t the larger cosine where the
// directions face the same way (s > 0), so that s / t stays at most 1.
double orenNayar(double albedo, double sigma, const glm::dvec3& wi, const glm::dvec3& wo) {
    CG_TODO("Task 27.4: the Oren-Nayar BRDF (Fujii's form)");
}

} // namespace brdf
