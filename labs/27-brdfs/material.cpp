// Lab 27-brdfs (given): the materials' dispatch (material.h) and the frame about a direction.
#include "material.h"

#include <cmath>
#include <stdexcept>

namespace brdf {

const char* modelName(Model m) {
    switch (m) {
    case Model::Lambertian:
        return "lambertian";
    case Model::Phong:
        return "phong";
    case Model::BlinnPhong:
        return "blinn-phong";
    case Model::CookTorrance:
        return "cook-torrance";
    case Model::OrenNayar:
        return "oren-nayar";
    }
    throw std::logic_error("unknown model");
}

const std::vector<Model>& allModels() {
    static const std::vector<Model> all = {Model::Lambertian, Model::Phong, Model::BlinnPhong,
                                           Model::CookTorrance, Model::OrenNayar};
    return all;
}

double phongExponent(double roughness) {
    return 2.0 / (roughness * roughness) - 2.0;
}
double ggxAlpha(double roughness) {
    return roughness;
}
double orenNayarSigma(double roughness) {
    return roughness;
}

double evaluate(const Material& m, const glm::dvec3& wi, const glm::dvec3& wo) {
    switch (m.model) {
    case Model::Lambertian:
        return lambertian(m.albedo, wi, wo);
    case Model::Phong:
        return m.albedo * phong(phongExponent(m.roughness), wi, wo);
    case Model::BlinnPhong:
        return m.albedo * blinnPhong(phongExponent(m.roughness), wi, wo);
    case Model::CookTorrance:
        return m.albedo * cookTorrance(ggxAlpha(m.roughness), m.f0, wi, wo);
    case Model::OrenNayar:
        return orenNayar(m.albedo, orenNayarSigma(m.roughness), wi, wo);
    }
    throw std::logic_error("unknown model");
}

double pdf(const Material& m, const glm::dvec3& wo, const glm::dvec3& wi) {
    switch (m.model) {
    case Model::Lambertian:
    case Model::OrenNayar:
        return cosinePdf(wi);
    case Model::Phong:
        return phongPdf(phongExponent(m.roughness), wo, wi);
    case Model::BlinnPhong:
        return blinnPhongPdf(phongExponent(m.roughness), wo, wi);
    case Model::CookTorrance:
        return ggxPdf(ggxAlpha(m.roughness), wo, wi);
    }
    throw std::logic_error("unknown model");
}

glm::dvec3 sample(const Material& m, const glm::dvec3& wo, glm::dvec2 u) {
    switch (m.model) {
    case Model::Lambertian:
    case Model::OrenNayar:
        return sampleCosine(u);
    case Model::Phong:
        return samplePhong(phongExponent(m.roughness), wo, u);
    case Model::BlinnPhong:
        return sampleBlinnPhong(phongExponent(m.roughness), wo, u);
    case Model::CookTorrance:
        return sampleGgx(ggxAlpha(m.roughness), wo, u);
    }
    throw std::logic_error("unknown model");
}

// Duff et al. 2017, listing 3: the branchless frame, exact to rounding for every a but -z.
Frame frameAbout(const glm::dvec3& a) {
    const double sign = std::copysign(1.0, a.z);
    const double p = -1.0 / (sign + a.z);
    const double q = a.x * a.y * p;
    return {glm::dvec3(1.0 + sign * a.x * a.x * p, sign * q, -sign * a.x),
            glm::dvec3(q, sign + a.y * a.y * p, -a.y), a};
}

glm::dvec3 Frame::toWorld(double cosTheta, double phi) const {
    const double sinTheta = std::sqrt(std::max(0.0, 1.0 - cosTheta * cosTheta));
    return t * (sinTheta * std::cos(phi)) + b * (sinTheta * std::sin(phi)) + a * cosTheta;
}

} // namespace brdf
