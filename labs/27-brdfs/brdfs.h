// Lab 27-brdfs: scattering functions (book chapter 27, §27.3-27.8).
//
// A BRDF f(wi, wo) says how much of the light arriving from direction wi leaves towards wo
// (§27.3). Four models, each written three ways: its value (evaluation), a way to draw
// directions wi from a density shaped like it (importance sampling, §27.5.5), and that density,
// pdf(wi), with respect to solid angle. A renderer estimates the light leaving a point as the
// average of f(wi, wo) L(wi) cos(theta_i) / pdf(wi) over sampled wi, so sampling and pdf must
// agree exactly, and the closer pdf follows f cos, the less noise.
//
// Directions are unit vectors in the surface's own frame: the normal is +z, so cos(theta) is
// w.z. wo points towards the viewer, wi towards the light; both leave the surface. A direction
// below the surface (z <= 0) scatters nothing: f = 0 and pdf = 0 there.
//
// This header is given: read it, don't edit it. You write the functions in brdfs.cpp.
#pragma once
#include "cg/todo.h" // CG_TODO, in the starter
#include <glm/glm.hpp>

namespace brdf {

// ---------------------------------------------------------------- 27.1 Lambertian

// Task 27.1 (§27.5.2): the Lambertian BRDF, the same value for every pair of
// directions above the surface: albedo / pi (albedo in [0, 1], the fraction reflected).
double lambertian(double albedo, const glm::dvec3& wi, const glm::dvec3& wo);

// Task 27.1 (§27.5.5; lab 30, Task 30.3): a direction uniformly distributed on the hemisphere
// z >= 0 from u in [0, 1)^2: z = u.x, phi = 2 pi u.y. Its density is 1 / (2 pi).
glm::dvec3 sampleUniform(glm::dvec2 u);
double uniformPdf(const glm::dvec3& wi); // 1 / (2 pi) above the surface, 0 below

// Task 27.1 (§27.5.5; lab 30, Task 30.3): a cosine-weighted direction: the point of the unit disk
// at radius sqrt(u.x) and angle phi = 2 pi u.y, lifted straight up onto the hemisphere. Its
// density is cos(theta) / pi, the shape of f cos for a Lambertian surface.
glm::dvec3 sampleCosine(glm::dvec2 u);
double cosinePdf(const glm::dvec3& wi); // wi.z / pi above the surface, 0 below

// ---------------------------------------------------------------- 27.2 Phong and Blinn-Phong

// The reflection of w about the normal: (-w.x, -w.y, w.z), the mirror direction (§27.5.1).
inline glm::dvec3 mirror(const glm::dvec3& w) {
    return {-w.x, -w.y, w.z};
}

// Task 27.2 (§27.5.3): the normalized Phong lobe, (n + 2) / (2 pi) cos^n(alpha), alpha the
// angle between wi and the mirror direction of wo (cos alpha clamped at 0). The factor
// (n + 2) / (2 pi) makes the light reflected at normal incidence exactly 1 for every exponent n.
double phong(double n, const glm::dvec3& wi, const glm::dvec3& wo);
// Task 27.2 (§27.5.5): a direction drawn with density (n + 1) / (2 pi) cos^n(alpha) about the
// mirror direction r of wo: cos(alpha) = u.x^(1 / (n + 1)), and phi = 2 pi u.y about r (the
// frame of r: frameAbout below). It may fall below the surface; such a direction is returned
// all the same (the caller sees pdf 0 there and draws nothing).
glm::dvec3 samplePhong(double n, const glm::dvec3& wo, glm::dvec2 u);
// Task 27.2: that density at wi: (n + 1) / (2 pi) cos^n(alpha) above the surface, 0 below.
double phongPdf(double n, const glm::dvec3& wo, const glm::dvec3& wi);

// Task 27.2 (§27.5.3): normalized Blinn-Phong, C cos^n(theta_h), theta_h the angle between the
// normal and the half vector h = normalize(wi + wo), with C = (n + 2) (n + 4) / (8 pi (2^(-n/2)
// + n)): the factor that makes the light reflected at normal incidence exactly 1 (the popular
// (n + 8) / (8 pi) is its approximation for large n, and reflects a little more than 1).
double blinnPhong(double n, const glm::dvec3& wi, const glm::dvec3& wo);
// Task 27.2 (§27.5.5): draw the half vector h with density (n + 1) / (2 pi) cos^n(theta_h) about
// the normal (cos(theta_h) = u.x^(1 / (n + 1)), phi = 2 pi u.y), and reflect wo about it:
// wi = 2 (wo . h) h - wo. May fall below the surface, as samplePhong.
glm::dvec3 sampleBlinnPhong(double n, const glm::dvec3& wo, glm::dvec2 u);
// Task 27.2: the density of that wi, with respect to wi's solid angle: the half vector's density
// times the Jacobian of h -> wi, 1 / (4 wo . h). 0 below the surface.
double blinnPhongPdf(double n, const glm::dvec3& wo, const glm::dvec3& wi);

// ---------------------------------------------------------------- 27.3 Cook-Torrance with GGX

// Task 27.3 (§27.8.3): the GGX (Trowbridge-Reitz) distribution of microfacet normals, with
// roughness alpha: D(h) = alpha^2 / (pi cos^4(theta_h) (alpha^2 + tan^2(theta_h))^2), 0 for
// h.z <= 0. It is normalized so that D(h) cos(theta_h) integrates to 1 over the hemisphere.
double ggxD(double alpha, const glm::dvec3& h);
// Task 27.3 (§27.8.2): Smith's masking for GGX, the fraction of microfacets seen from w:
// G1(w) = 2 / (1 + sqrt(1 + alpha^2 tan^2(theta))), 0 for w.z <= 0.
double smithG1(double alpha, const glm::dvec3& w);
// Task 27.3 (§27.8.1-27.8.3): the Cook-Torrance BRDF D(h) G(wi, wo) F(wo . h) / (4 cos(theta_i)
// cos(theta_o)), with G = G1(wi) G1(wo) and Schlick's Fresnel F = f0 + (1 - f0) (1 - wo . h)^5.
// f0 = 1 reflects everything (the white furnace's metal).
double cookTorrance(double alpha, double f0, const glm::dvec3& wi, const glm::dvec3& wo);
// Task 27.3 (§27.5.5): draw h with density D(h) cos(theta_h): tan^2(theta_h) = alpha^2 u.x /
// (1 - u.x), phi = 2 pi u.y; reflect wo about h. May fall below the surface.
glm::dvec3 sampleGgx(double alpha, const glm::dvec3& wo, glm::dvec2 u);
// Task 27.3: that density with respect to wi: D(h) cos(theta_h) / (4 wo . h); 0 below.
double ggxPdf(double alpha, const glm::dvec3& wo, const glm::dvec3& wi);

// ---------------------------------------------------------------- 27.4 Oren-Nayar

// Task 27.4 (§27.8.4): rough diffuse reflection after Oren and Nayar, in the form of Fujii's "A
// tiny improvement of Oren-Nayar reflectance model", whose constants keep the reflected light
// at most the incident light at every angle (the qualitative model's do not: at grazing angles
// and small sigma it reflects up to 1.5% more than arrives). With s = wi . wo - cos(theta_i)
// cos(theta_o), which is sin(theta_i) sin(theta_o) cos(phi_i - phi_o), and t = max(cos(theta_i),
// cos(theta_o)) where s > 0 (1 where s <= 0):
//     f = albedo (A + B s / t),  A = 1 / (pi + (pi / 2 - 2 / 3) sigma),  B = sigma A,
// sigma in [0, 1] the surface's roughness. sigma = 0 is Lambertian. Its sampling is Task 27.1's
// cosine-weighted density.
double orenNayar(double albedo, double sigma, const glm::dvec3& wi, const glm::dvec3& wo);

// ---------------------------------------------------------------- given

// An orthonormal frame (t, b, a) about the unit vector a, so that a direction given by its
// angles about a is t sin(theta) cos(phi) + b sin(theta) sin(phi) + a cos(theta). Continuous in
// a everywhere but at a.z = -1 (Duff et al. 2017, "Building an Orthonormal Basis, Revisited").
struct Frame {
    glm::dvec3 t, b, a;
    glm::dvec3 toWorld(double cosTheta, double phi) const;
};
Frame frameAbout(const glm::dvec3& a);

} // namespace brdf
