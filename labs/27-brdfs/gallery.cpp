// Lab 27-brdfs (given): the sphere gallery (gallery.h).
#include "gallery.h"

#include "cg/camera.h"
#include "cg/eye_ray.h"
#include "cg/parallel.h"
#include "cg/progress.h"
#include "cg/rng.h"

#include <cmath>
#include <optional>

namespace brdf {

namespace {

constexpr double kPi = 3.14159265358979323846;

// The scene: unit spheres in a row along x, seen from above the row's middle.
constexpr double kSpacing = 2.4;
const glm::dvec3 kSunDirection = glm::normalize(glm::dvec3(-1.0, 1.6, 1.4)); // towards the sun
// A large sun (20 degrees in radius), so that directions drawn by the BRDFs alone find it often
// enough for a smooth picture at a few hundred samples.
const double kSunCosRadius = std::cos(20.0 * kPi / 180);
constexpr double kSunRadiance = 7.5; // irradiance 7.5 pi sin^2(20 deg) = 2.76 facing it
constexpr double kSkyRadiance = 0.2; // every other direction, above and below
const glm::vec3 kTints[] = {{1.0f, 0.55f, 0.35f},
                            {0.45f, 0.75f, 1.0f},
                            {0.55f, 1.0f, 0.5f},
                            {1.0f, 0.85f, 0.4f},
                            {0.85f, 0.6f, 1.0f}};

glm::dvec3 centre(int i, int count) {
    return {(i - 0.5 * (count - 1)) * kSpacing, 0.0, 0.0};
}

// The nearest hit of o + t d (d unit) with the unit sphere about c, for t > tMin.
std::optional<double> hitSphere(const glm::dvec3& c, const glm::dvec3& o, const glm::dvec3& d,
                                double tMin) {
    const glm::dvec3 oc = o - c;
    const double b = glm::dot(oc, d);
    const double disc = b * b - (glm::dot(oc, oc) - 1.0);
    if (disc < 0) return std::nullopt;
    const double s = std::sqrt(disc);
    // The nearer root without cancellation: c / q and q, q = -b - sign(b) s (t1 t2 = |oc|^2 - 1).
    const double q = -b - std::copysign(s, b);
    double t0 = q, t1 = (glm::dot(oc, oc) - 1.0) / q;
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > tMin) return t0;
    if (t1 > tMin) return t1;
    return std::nullopt;
}

// Radiance arriving along world direction d from the point p of sphere `self`.
double incoming(const glm::dvec3& p, const glm::dvec3& d, int self, int count) {
    for (int j = 0; j < count; ++j)
        if (j != self && hitSphere(centre(j, count), p, d, 0.0)) return 0.0; // blocked
    return glm::dot(d, kSunDirection) >= kSunCosRadius ? kSunRadiance : kSkyRadiance;
}

} // namespace

std::vector<Material> galleryMaterials(double roughness) {
    std::vector<Material> all;
    for (Model m : allModels())
        all.push_back(Material{m, 0.8, roughness, 0.9});
    return all;
}

cg::ImageEstimate renderGallery(const std::vector<Material>& materials, int width, int height,
                                int spp, uint64_t seed, bool quiet) {
    const int count = int(materials.size());
    cg::Camera camera;
    camera.position = {0.0, 2.0, 14.0};
    camera.target = {0.0, 0.0, 0.0};
    camera.verticalFovDegrees = 13.0;
    cg::ImageEstimate out{cg::Image(width, height), cg::Image(width, height)};
    constexpr int kTile = 16;
    cg::Progress progress(
        "gallery", long((width + kTile - 1) / kTile) * ((height + kTile - 1) / kTile), quiet);
    cg::parallelTiles(
        width, height, kTile,
        [&](const cg::Tile& tile) {
            for (int y = tile.y0; y < tile.y1; ++y)
                for (int x = tile.x0; x < tile.x1; ++x) {
                    const cg::EyeRay ray =
                        cg::eyeRayThrough(camera, width, height, x + 0.5, y + 0.5);
                    int nearest = -1;
                    double tNearest = INFINITY;
                    for (int i = 0; i < count; ++i)
                        if (auto t = hitSphere(centre(i, count), ray.origin, ray.direction, 0.0);
                            t && *t < tNearest) {
                            tNearest = *t;
                            nearest = i;
                        }
                    if (nearest < 0) { // the sky, with no variance
                        out.mean.setRgb(x, y, glm::vec3(float(kSkyRadiance)));
                        continue;
                    }
                    const glm::dvec3 p = ray.origin + tNearest * ray.direction;
                    const Frame frame = frameAbout(glm::normalize(p - centre(nearest, count)));
                    const auto local = [&](const glm::dvec3& w) {
                        return glm::dvec3(glm::dot(w, frame.t), glm::dot(w, frame.b),
                                          glm::dot(w, frame.a));
                    };
                    const glm::dvec3 wo = local(-ray.direction);
                    const Material& m = materials[size_t(nearest)];
                    cg::RunningStats stats;
                    for (int s = 0; s < spp; ++s) {
                        cg::Rng rng =
                            cg::Rng::forPixel(uint32_t(x), uint32_t(y), uint32_t(s), seed);
                        const glm::dvec2 u(rng.uniformDouble(), rng.uniformDouble());
                        const glm::dvec3 wi = sample(m, wo, u);
                        const double p_wi = pdf(m, wo, wi);
                        double value = 0;
                        if (p_wi > 0) {
                            const glm::dvec3 world =
                                frame.t * wi.x + frame.b * wi.y + frame.a * wi.z;
                            value = evaluate(m, wi, wo) * wi.z / p_wi *
                                    incoming(p, glm::normalize(world), nearest, count);
                        }
                        stats.add(value);
                    }
                    const glm::vec3 tint = kTints[nearest % 5];
                    out.mean.setRgb(x, y, tint * float(stats.mean()));
                    out.variance.setRgb(x, y, tint * tint * float(stats.varianceOfMean()));
                }
        },
        &progress);
    return out;
}

} // namespace brdf
