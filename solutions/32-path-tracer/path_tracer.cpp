// Lab 32: a path tracer (Chapter 32). Your file: tasks 32.1-32.8. tracer.cpp calls
// pathRadiance for every sample of every pixel; read it, do not edit it.
#include "path_tracer.h"

#include <cg/todo.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

namespace lab32 {

constexpr double kPi = std::numbers::pi;

// Task 32.1: hemisphere sampling (§30.3.6-30.3.8). Uniform: cos(theta) uniform in [0, 1], so the
// density is 1 / (2 pi) everywhere. Cosine-weighted (Malley's method): a uniform point on the
// unit disk, lifted to the hemisphere; the density is cos(theta) / pi.
DirectionSample sampleUniformHemisphere(const glm::dvec3& normal, double u1, double u2) {
    const double z = u1, r = std::sqrt(std::max(0.0, 1.0 - z * z)), phi = 2.0 * kPi * u2;
    return {fromLocal(normal, {r * std::cos(phi), r * std::sin(phi), z}), 1.0 / (2.0 * kPi)};
}

DirectionSample sampleCosineHemisphere(const glm::dvec3& normal, double u1, double u2) {
    const double r = std::sqrt(u1), phi = 2.0 * kPi * u2;
    const double z = std::sqrt(std::max(0.0, 1.0 - u1));
    return {fromLocal(normal, {r * std::cos(phi), r * std::sin(phi), z}), z / kPi};
}

double hemispherePdf(Sampler sampler, const glm::dvec3& normal, const glm::dvec3& direction) {
    const double c = glm::dot(normal, direction);
    if (c <= 0.0)
        return 0.0;
    return sampler == Sampler::Uniform ? 1.0 / (2.0 * kPi) : c / kPi;
}

// Task 32.2: the BSDF (§32.3). Zero when either direction is below the surface.
glm::vec3 bsdf(const cg::Material& material, const glm::dvec3& normal, const glm::dvec3& wi,
               const glm::dvec3& wo) {
    if (glm::dot(normal, wi) <= 0.0 || glm::dot(normal, wo) <= 0.0)
        return glm::vec3(0.0f);
    glm::vec3 f = material.diffuse / float(kPi);
    if (material.glossy != glm::vec3(0.0f)) {
        const glm::dvec3 h = glm::normalize(wi + wo);
        const double s = material.shininess;
        f += material.glossy *
             float((s + 8.0) / (8.0 * kPi) * std::pow(std::max(0.0, glm::dot(normal, h)), s));
    }
    return f;
}

// Task 32.3: light sampling (§32.5.2). The triangle: the first whose cdf exceeds u1. The
// point: barycentrics (1 - sqrt(u2), sqrt(u2) (1 - u3), sqrt(u2) u3) are uniform on it. The
// density: 1 / total area. Per steradian: dA = r^2 dw / cos(theta_light).
LightSample sampleLight(const Lights& lights, double u1, double u2, double u3) {
    const size_t i = std::min(size_t(std::upper_bound(lights.cdf.begin(), lights.cdf.end(), u1) -
                                     lights.cdf.begin()),
                              lights.cdf.size() - 1);
    const cg::Triangle& t = lights.scene->triangles[size_t(lights.triangles[i])];
    const double s = std::sqrt(u2);
    const glm::dvec3 p = (1.0 - s) * t.p[0] + s * (1.0 - u3) * t.p[1] + s * u3 * t.p[2];
    const glm::dvec3 n = glm::normalize(glm::cross(t.p[1] - t.p[0], t.p[2] - t.p[0]));
    return {p, n, lights.scene->materials[size_t(t.material)].emission, 1.0 / lights.totalArea};
}

double lightPdfSolidAngle(double pdfArea, double distance, double cosThetaLight) {
    if (cosThetaLight <= 0.0)
        return 0.0;
    return pdfArea * distance * distance / cosThetaLight;
}

// Task 32.4: the power heuristic, w = pdfA^2 / (pdfA^2 + pdfB^2); the weights of the two
// strategies sum to 1 wherever either can draw the sample.
double powerHeuristic(double pdfA, double pdfB) {
    // As one ratio: pdfA^2 overflows to inf above about 1e154 (inf / inf is NaN) and underflows
    // to 0 below about 1e-162 (0 / 0); with r = pdfB / pdfA, 1 / (1 + r^2) holds for any two.
    if (!(pdfA > 0.0)) return 0.0;
    const double r = pdfB / pdfA;
    return 1.0 / (1.0 + r * r);
}

// Task 32.5: the offset. Embree's float hit point is off by a few units in the last place of
// the scene's coordinates, about 1e-7 of its size; 1e-5 of the size clears that with a factor
// of 100 and is far below any feature of a scene.
glm::dvec3 offsetOrigin(const glm::dvec3& point, const glm::dvec3& normal, double sceneSize) {
    const double m = std::max({std::abs(point.x), std::abs(point.y), std::abs(point.z)});
    return point + normal * (1e-5 * std::max(m, sceneSize));
}

// Task 32.6: the path tracer (§32.5). Throughput beta is the product of f cos / pdf over the
// bounces so far; light reaches the camera either by a bounce that hits an emitter or by a
// light sample at a bounce, and MIS weights the two so that each path is counted once.
glm::vec3 pathRadiance(const Tracer& tracer, Ray ray, cg::Rng& rng, const Strategy& strategy) {
    constexpr int kRouletteAfter = 3, kMaxBounces = 10000; // roulette ends paths long before
    const Lights& lights = tracer.lights();
    const bool nee = strategy.nextEvent && !lights.triangles.empty();
    glm::dvec3 L(0.0), beta(1.0);
    double bouncePdf = 0.0; // the density of the last bounce's direction
    for (int depth = 0; depth < kMaxBounces; ++depth) {
        const std::optional<Surface> s = tracer.hit(ray);
        if (!s) {
            L += beta * glm::dvec3(tracer.scene().background);
            break;
        }
        const cg::Material& m = *s->material;
        const glm::dvec3 wo = -ray.direction;
        // Light found by the bounce (or by the eye ray).
        if (s->front && m.emission != glm::vec3(0.0f)) {
            double w = 1.0;
            if (depth > 0 && nee) {
                const double pl = lightPdfSolidAngle(1.0 / lights.totalArea, s->distance,
                                                     glm::dot(s->normal, wo));
                w = strategy.mis ? powerHeuristic(bouncePdf, pl) : 0.0;
            }
            L += beta * glm::dvec3(m.emission) * w;
        }
        if (m.diffuse == glm::vec3(0.0f) && m.glossy == glm::vec3(0.0f))
            break; // a black surface: nothing more reflects
        const glm::dvec3 origin = offsetOrigin(s->point, s->normal, tracer.sceneSize());
        // Light found by a light sample (next-event estimation).
        if (nee) {
            const LightSample ls = sampleLight(lights, rng.uniformDouble(), rng.uniformDouble(),
                                               rng.uniformDouble());
            glm::dvec3 wi = ls.point - s->point;
            const double d = glm::length(wi);
            wi /= d;
            const double cosSurface = glm::dot(s->normal, wi);
            const double cosLight = -glm::dot(ls.normal, wi);
            if (cosSurface > 0.0 && cosLight > 0.0 && !tracer.occluded(origin, ls.point)) {
                const double pl = lightPdfSolidAngle(ls.pdfArea, d, cosLight);
                const double pb = hemispherePdf(strategy.sampler, s->normal, wi);
                const double w = strategy.mis ? powerHeuristic(pl, pb) : 1.0;
                L += beta * glm::dvec3(bsdf(m, s->normal, wi, wo)) * glm::dvec3(ls.radiance) *
                     (cosSurface * w / pl);
            }
        }
        // The bounce.
        const double u1 = rng.uniformDouble(), u2 = rng.uniformDouble();
        const DirectionSample ds = strategy.sampler == Sampler::Uniform
                                       ? sampleUniformHemisphere(s->normal, u1, u2)
                                       : sampleCosineHemisphere(s->normal, u1, u2);
        const double cosTheta = glm::dot(s->normal, ds.direction);
        if (ds.pdf <= 0.0 || cosTheta <= 0.0)
            break;
        beta *= glm::dvec3(bsdf(m, s->normal, ds.direction, wo)) * (cosTheta / ds.pdf);
        bouncePdf = ds.pdf;
        // Russian roulette (§32.5.2): continue with probability q, and divide by it. q is the
        // throughput itself (at most 1), so a survivor's throughput is about 1 and no path
        // carries a huge weight; capping q lower (at 0.95, say) makes the variance infinite
        // where the albedo is higher than the cap.
        if (depth + 1 >= kRouletteAfter) {
            const double q = std::min(1.0, std::max({beta.x, beta.y, beta.z}));
            if (rng.uniformDouble() >= q)
                break;
            beta /= q;
        }
        ray = {origin, ds.direction};
    }
    return glm::vec3(L);
}

// Task 32.7: photon tracing. A photon's power: Phi = L_e pi A / count, the lamp's power shared
// (the light sample's density is 1/A, the direction's cos / pi, so L_e cos / (p_A p_w) / count).
std::vector<Photon> tracePhotons(const Tracer& tracer, int count, cg::Rng& rng) {
    std::vector<Photon> photons;
    const Lights& lights = tracer.lights();
    if (lights.triangles.empty() || count <= 0)
        return photons;
    for (int i = 0; i < count; ++i) {
        const LightSample ls =
            sampleLight(lights, rng.uniformDouble(), rng.uniformDouble(), rng.uniformDouble());
        const DirectionSample d =
            sampleCosineHemisphere(ls.normal, rng.uniformDouble(), rng.uniformDouble());
        glm::dvec3 power =
            glm::dvec3(ls.radiance) * (std::numbers::pi * lights.totalArea / double(count));
        Ray ray{offsetOrigin(ls.point, ls.normal, tracer.sceneSize()), d.direction};
        for (int bounce = 0; bounce < 10000; ++bounce) {
            const std::optional<Surface> s = tracer.hit(ray);
            if (!s)
                break;
            const cg::Material& m = *s->material;
            if (m.diffuse != glm::vec3(0.0f))
                photons.push_back({s->point, -ray.direction, glm::vec3(power)});
            const DirectionSample b =
                sampleCosineHemisphere(s->normal, rng.uniformDouble(), rng.uniformDouble());
            const double cosTheta = glm::dot(s->normal, b.direction);
            if (b.pdf <= 0.0 || cosTheta <= 0.0)
                break;
            const glm::dvec3 scale =
                glm::dvec3(bsdf(m, s->normal, -ray.direction, b.direction)) * (cosTheta / b.pdf);
            const double q = std::min(1.0, std::max({scale.x, scale.y, scale.z}));
            if (q <= 0.0 || rng.uniformDouble() >= q)
                break;
            power *= scale / q;
            ray = {offsetOrigin(s->point, s->normal, tracer.sceneSize()), b.direction};
        }
    }
    return photons;
}

// Task 32.8: the density estimate.
glm::vec3 photonRadiance(const PhotonMap& map, const Surface& s, const glm::dvec3& wo) {
    glm::dvec3 sum(0.0);
    map.forEachNear(s.point, [&](const Photon& p) {
        if (glm::dot(p.incoming, s.normal) > 0.0)
            sum += glm::dvec3(bsdf(*s.material, s.normal, p.incoming, wo)) * glm::dvec3(p.power);
    });
    return glm::vec3(sum / (std::numbers::pi * map.radius() * map.radius()));
}

} // namespace lab32
