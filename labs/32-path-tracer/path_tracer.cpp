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
    CG_TODO("Task 32.1: a uniform direction on the hemisphere and its pdf");
}

DirectionSample sampleCosineHemisphere(const glm::dvec3& normal, double u1, double u2) {
    CG_TODO("Task 32.1: a cosine-weighted direction and its pdf");
}

double hemispherePdf(Sampler sampler, const glm::dvec3& normal, const glm::dvec3& direction) {
    CG_TODO("Task 32.1: the density of a sampler at a direction");
}

// Task 32.2: the BSDF (§32.3). Zero when either direction is below the surface.
glm::vec3 bsdf(const cg::Material& material, const glm::dvec3& normal, const glm::dvec3& wi,
               const glm::dvec3& wo) {
    CG_TODO("Task 32.2: Lambertian plus normalized Blinn-Phong");
}

// Task 32.3: light sampling (§32.5.2). The triangle: the first whose cdf exceeds u1. The
// point: barycentrics (1 - sqrt(u2), sqrt(u2) (1 - u3), sqrt(u2) u3) are uniform on it. The
// density: 1 / total area. Per steradian: dA = r^2 dw / cos(theta_light).
LightSample sampleLight(const Lights& lights, double u1, double u2, double u3) {
    CG_TODO("Task 32.3: a uniform point on the emissive triangles");
}

double lightPdfSolidAngle(double pdfArea, double distance, double cosThetaLight) {
    CG_TODO("Task 32.3: the area density as a density per steradian");
}

// Task 32.4: the power heuristic, w = pdfA^2 / (pdfA^2 + pdfB^2); the weights of the two
// strategies sum to 1 wherever either can draw the sample.
double powerHeuristic(double pdfA, double pdfB) {
    CG_TODO("Task 32.4: the power heuristic weight");
}

// Task 32.5: the offset. Embree's float hit point is off by a few units in the last place of
// the scene's coordinates, about 1e-7 of its size; 1e-5 of the size clears that with a factor
// of 100 and is far below any feature of a scene.
glm::dvec3 offsetOrigin(const glm::dvec3& point, const glm::dvec3& normal, double sceneSize) {
    CG_TODO("Task 32.5: a ray origin off the surface, scaled with the scene");
}

// Task 32.6: the path tracer (§32.5). Throughput beta is the product of f cos / pdf over the
// bounces so far; light reaches the camera either by a bounce that hits an emitter or by a
// light sample at a bounce, and MIS weights the two so that each path is counted once.
glm::vec3 pathRadiance(const Tracer& tracer, Ray ray, cg::Rng& rng, const Strategy& strategy) {
    CG_TODO("Task 32.6: the path tracer");
}

// Task 32.7: photon tracing. A photon's power: Phi = L_e pi A / count, the lamp's power shared
// (the light sample's density is 1/A, the direction's cos / pi, so L_e cos / (p_A p_w) / count).
std::vector<Photon> tracePhotons(const Tracer& tracer, int count, cg::Rng& rng) {
    CG_TODO("Task 32.7: photons from the lights, stored where they land");
}

// Task 32.8: the density estimate.
glm::vec3 photonRadiance(const PhotonMap& map, const Surface& s, const glm::dvec3& wo) {
    CG_TODO("Task 32.8: radiance from the photons near a point");
}

} // namespace lab32
