// Lab 27-brdfs (given): the four models as one material, the way a renderer calls them. Each
// material has one roughness in (0, 1], mapped onto each model's own parameter below, so that
// one slider moves every model from nearly a mirror (or nearly Lambertian) to very rough.
#pragma once
#include "brdfs.h"
#include <string>
#include <vector>

namespace brdf {

enum class Model { Lambertian, Phong, BlinnPhong, CookTorrance, OrenNayar };
constexpr int kModels = 5;
// "lambertian", "phong", "blinn-phong", "cook-torrance", "oren-nayar"
const char* modelName(Model m);
const std::vector<Model>& allModels();

struct Material {
    Model model = Model::Lambertian;
    double albedo = 1.0;    // in [0, 1]: diffuse albedo, or the specular lobe's scale
    double roughness = 0.5; // in (0, 1]
    double f0 = 1.0;        // Cook-Torrance: Fresnel reflectance at normal incidence
};

// The models' own parameters from the roughness r. Phong and Blinn-Phong: the exponent
// 2 / r^2 - 2, whose lobe is about as wide as GGX's with alpha = r (Walter et al. 2007,
// "Microfacet Models for Refraction through Rough Surfaces", their section 5.2). GGX: alpha = r.
// Oren-Nayar (Fujii's form): sigma = r.
double phongExponent(double roughness);
double ggxAlpha(double roughness);
double orenNayarSigma(double roughness);

// f(wi, wo), the density of the material's importance sampling, and one sample from it: the
// student's functions of brdfs.h, chosen by model. Lambertian and Oren-Nayar sample the cosine
// density; the specular models their own lobes, scaled by albedo.
double evaluate(const Material& m, const glm::dvec3& wi, const glm::dvec3& wo);
double pdf(const Material& m, const glm::dvec3& wo, const glm::dvec3& wi);
glm::dvec3 sample(const Material& m, const glm::dvec3& wo, glm::dvec2 u);

} // namespace brdf
