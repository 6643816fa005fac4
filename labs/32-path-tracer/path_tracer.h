// Lab 32: a path tracer (Chapter 32, "Rendering in Practice"; the estimators of Chapters 30
// and 31). Your functions, declared here, are in path_tracer.cpp: tasks 32.1-32.8.
// tracer.h gives the scene, its ray queries and the pixel loop around them.
#pragma once
#include "tracer.h"

#include <cg/rng.h>
#include <cg/scene.h>
#include <glm/vec3.hpp>
#include <vector>

namespace lab32 {

// A direction drawn from a pdf over the hemisphere above a normal, and its density there.
struct DirectionSample {
    glm::dvec3 direction; // unit, in world space
    double pdf;           // per steradian (solid angle)
};

// Task 32.1: hemisphere sampling (§30.3.6, §30.3.8). u1, u2 are uniform in [0, 1).
DirectionSample sampleUniformHemisphere(const glm::dvec3& normal, double u1, double u2);
DirectionSample sampleCosineHemisphere(const glm::dvec3& normal, double u1, double u2);
// The density of `sampler` at a direction (0 below the surface).
double hemispherePdf(Sampler sampler, const glm::dvec3& normal, const glm::dvec3& direction);

// Task 32.2: the BSDF f(wi, wo) of a scene material (§32.3; the same model as lab 15):
// Lambertian rho_d / pi plus normalized Blinn-Phong rho_s (s + 8) / (8 pi) cos^s(theta_h).
// wi (towards the light) and wo (towards the viewer) are unit and point away from the surface.
glm::vec3 bsdf(const cg::Material& material, const glm::dvec3& normal, const glm::dvec3& wi,
               const glm::dvec3& wo);

// A point drawn on the scene's emissive triangles.
struct LightSample {
    glm::dvec3 point;   // on the light
    glm::dvec3 normal;  // the light's unit face normal there (it emits on this side)
    glm::vec3 radiance; // the light's emission, W/(m^2 sr)
    double pdfArea;     // per square metre of light
};

// Task 32.3: light sampling (§32.5.2). Pick an emissive triangle in proportion to its area
// (lights.cdf), then a uniform point on it; u1, u2, u3 are uniform in [0, 1). And the
// conversion of the area density to one per steradian as seen from a point `distance` away,
// where the direction makes angle theta_light with the light's normal.
LightSample sampleLight(const Lights& lights, double u1, double u2, double u3);
double lightPdfSolidAngle(double pdfArea, double distance, double cosThetaLight);

// Task 32.4: the power heuristic (beta = 2) weight of a sample drawn from the strategy with
// density pdfA when another strategy could have drawn it with density pdfB (§31.18.4; Veach).
double powerHeuristic(double pdfA, double pdfB);

// Task 32.5: where a ray leaving a surface starts (§32.5.1). The hit point Embree reports
// carries a single-precision rounding error that grows with the scene's size; the offset
// along the normal must grow with it, or the ray hits its own surface.
glm::dvec3 offsetOrigin(const glm::dvec3& point, const glm::dvec3& normal, double sceneSize);

// Task 32.6: the radiance arriving along `ray` (§32.5): a path of bounces sampled with
// strategy.sampler; with strategy.nextEvent, a light sample at every bounce, whose light
// found by the bounce is then weighted by the power heuristic (strategy.mis) or not counted
// (without mis); Russian roulette after the first bounces. Unbiased whatever the strategy.
glm::vec3 pathRadiance(const Tracer& tracer, Ray ray, cg::Rng& rng, const Strategy& strategy);

// Task 32.7: photon tracing (§32.6; Jensen 2001). `count` photons leave the lights: each from
// a light sample, in a cosine-weighted direction about the light's normal, carrying an equal
// share of the lights' power (L_e pi A for a lamp of radiance L_e and area A). At every
// surface it reaches that reflects diffusely, a photon is stored; then it bounces as a path
// does (a cosine-weighted direction, its power times f cos / pdf) under Russian roulette.
std::vector<Photon> tracePhotons(const Tracer& tracer, int count, cg::Rng& rng);

// Task 32.8: the density estimate (§32.6). The radiance leaving surface s towards wo: the sum
// over the photons within map.radius() that arrived from s's side, of f(incoming, wo) times
// their power, divided by the area pi r^2 of the disk they were gathered from.
glm::vec3 photonRadiance(const PhotonMap& map, const Surface& s, const glm::dvec3& wo);

} // namespace lab32
