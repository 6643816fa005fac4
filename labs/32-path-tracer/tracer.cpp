#include "tracer.h"

#include "path_tracer.h"

#include <algorithm>
#include <atomic>
#include <cg/error.h>
#include <cg/eye_ray.h>
#include <cg/progress.h>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <glm/vec3.hpp>

namespace lab32 {

namespace {
thread_local long tQueries = 0;

double triangleArea(const cg::Triangle& t) {
    return 0.5 * glm::length(glm::cross(t.p[1] - t.p[0], t.p[2] - t.p[0]));
}

double diagonal(const cg::Scene& scene) {
    if (scene.triangles.empty()) return 0.0;
    glm::dvec3 lo(INFINITY), hi(-INFINITY);
    for (const cg::Triangle& t : scene.triangles)
        for (const glm::dvec3& p : t.p) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
    return glm::length(hi - lo);
}
} // namespace

Lights findLights(const cg::Scene& scene) {
    Lights l;
    l.scene = &scene;
    for (size_t i = 0; i < scene.triangles.size(); ++i) {
        const cg::Material& m = scene.materials[size_t(scene.triangles[i].material)];
        const double area = triangleArea(scene.triangles[i]);
        if (m.emission != glm::vec3(0.0f) && area > 0.0) {
            l.triangles.push_back(int(i));
            l.totalArea += area;
            l.cdf.push_back(l.totalArea);
        }
    }
    for (double& c : l.cdf)
        c /= l.totalArea;
    if (!l.cdf.empty()) l.cdf.back() = 1.0;
    return l;
}

Tracer::Tracer(const cg::Scene& scene)
    : scene_(scene), rays_(scene), lights_(findLights(scene)), sceneSize_(diagonal(scene)) {}

std::optional<Surface> Tracer::hit(const Ray& ray) const {
    ++tQueries;
    const auto h = rays_.closestHit(ray.origin, ray.direction);
    if (!h) return std::nullopt;
    const cg::Triangle& tri = scene_.triangles[size_t(h->triangle)];
    const bool front = glm::dot(h->faceNormal, ray.direction) < 0.0;
    return Surface{ray.origin + h->t * ray.direction, front ? h->faceNormal : -h->faceNormal, front,
                   h->t, &scene_.materials[size_t(tri.material)]};
}

bool Tracer::occluded(const glm::dvec3& from, const glm::dvec3& to) const {
    ++tQueries;
    return rays_.anyHit(from, to - from, 0.0, 1.0 - 1e-4);
}

long Tracer::queriesOnThisThread() {
    return tQueries;
}

glm::dvec3 fromLocal(const glm::dvec3& n, const glm::dvec3& local) {
    const double sign = std::copysign(1.0, n.z);
    const double a = -1.0 / (sign + n.z), b = n.x * n.y * a;
    const glm::dvec3 t(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x);
    const glm::dvec3 bt(b, sign + n.y * n.y * a, -n.y);
    return local.x * t + local.y * bt + local.z * n;
}

Ray eyeRay(const cg::Camera& camera, int width, int height, double x, double y) {
    const cg::EyeRay ray = cg::eyeRayThrough(camera, width, height, x, y); // GLM's unProject
    return {ray.origin, ray.direction};
}

namespace {

// The pixel loop both renderers share: opts.spp jittered eye rays per pixel, each pixel's mean
// of radiance(ray, rng) and the variance of that mean.
using RadianceFn = std::function<glm::vec3(const Ray&, cg::Rng&)>;
cg::ImageEstimate renderSamples(const Tracer& tracer, const RenderOptions& opts, const char* label,
                                const RadianceFn& radiance) {
    if (opts.width < 1 || opts.height < 1 || opts.spp < 1)
        throw cg::InputError("render: the image size and samples per pixel must be at least 1");
    cg::ImageEstimate e{cg::Image(opts.width, opts.height), cg::Image(opts.width, opts.height)};
    constexpr int kTile = 16;
    const long tiles = long((opts.width + kTile - 1) / kTile) * ((opts.height + kTile - 1) / kTile);
    cg::Progress progress(label, tiles, opts.quiet);
    std::atomic<long> queries{0};
    cg::parallelTiles(
        opts.width, opts.height, kTile,
        [&](const cg::Tile& t) {
            const long queriesBefore = Tracer::queriesOnThisThread();
            for (int y = t.y0; y < t.y1; ++y)
                for (int x = t.x0; x < t.x1; ++x) {
                    cg::RunningStats s[3];
                    for (int k = 0; k < opts.spp; ++k) {
                        cg::Rng rng =
                            cg::Rng::forPixel(uint32_t(x), uint32_t(y), uint32_t(k), opts.seed);
                        const double px = x + rng.uniformDouble(), py = y + rng.uniformDouble();
                        const Ray ray =
                            eyeRay(tracer.scene().camera, opts.width, opts.height, px, py);
                        const glm::vec3 L = radiance(ray, rng);
                        for (int c = 0; c < 3; ++c)
                            s[c].add(double(L[c]));
                    }
                    for (int c = 0; c < 3; ++c) {
                        e.mean.pixel(x, y)[c] = float(s[c].mean());
                        e.variance.pixel(x, y)[c] = float(s[c].varianceOfMean());
                    }
                }
            queries += Tracer::queriesOnThisThread() - queriesBefore;
            if (opts.tileDone) opts.tileDone(e.mean, t);
        },
        &progress);
    if (opts.rayQueries) *opts.rayQueries += queries;
    return e;
}

} // namespace

cg::ImageEstimate render(const Tracer& tracer, const RenderOptions& opts) {
    return renderSamples(tracer, opts, "path tracing", [&](const Ray& ray, cg::Rng& rng) {
        return pathRadiance(tracer, ray, rng, opts.strategy);
    });
}

PhotonMap::PhotonMap(std::vector<Photon> photons, double radius) : radius_(radius) {
    if (!(radius > 0.0) || !std::isfinite(radius))
        throw cg::InputError("photon map: the search radius must be positive");
    std::vector<std::pair<uint64_t, size_t>> order(photons.size());
    for (size_t i = 0; i < photons.size(); ++i)
        order[i] = {key(cellOf(photons[i].position)), i};
    std::sort(order.begin(), order.end());
    photons_.reserve(photons.size());
    for (size_t i = 0; i < order.size(); ++i) {
        if (i == 0 || order[i].first != order[i - 1].first) cells_.push_back({order[i].first, i});
        photons_.push_back(photons[order[i].second]);
    }
}

glm::ivec3 PhotonMap::cellOf(const glm::dvec3& p) const {
    return glm::ivec3(glm::floor(p / radius_));
}

// 21 bits per coordinate (cells -2^20 .. 2^20 - 1, wrapping beyond: a far cell may share a
// key with a near one, which costs a few distance tests, never a wrong answer).
uint64_t PhotonMap::key(const glm::ivec3& c) const {
    const auto bits = [](int v) { return uint64_t(uint32_t(v) & 0x1fffffu); };
    return (bits(c.x) << 42) | (bits(c.y) << 21) | bits(c.z);
}

void PhotonMap::forEachNear(const glm::dvec3& p,
                            const std::function<void(const Photon&)>& visit) const {
    const glm::ivec3 c = cellOf(p);
    const double r2 = radius_ * radius_;
    for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const uint64_t k = key(c + glm::ivec3(dx, dy, dz));
                const auto it = std::lower_bound(cells_.begin(), cells_.end(),
                                                 std::pair<uint64_t, size_t>{k, 0});
                if (it == cells_.end() || it->first != k) continue;
                const size_t end = it + 1 == cells_.end() ? photons_.size() : (it + 1)->second;
                for (size_t i = it->second; i < end; ++i) {
                    const glm::dvec3 d = photons_[i].position - p;
                    if (glm::dot(d, d) <= r2) visit(photons_[i]);
                }
            }
}

cg::ImageEstimate renderPhotons(const Tracer& tracer, const PhotonMap& map,
                                const RenderOptions& opts) {
    return renderSamples(tracer, opts, "photon map", [&](const Ray& ray, cg::Rng&) {
        glm::vec3 L = tracer.scene().background;
        if (const auto hit = tracer.hit(ray)) {
            L = hit->front ? hit->material->emission : glm::vec3(0.0f);
            L += photonRadiance(map, *hit, -ray.direction);
        }
        return L;
    });
}

cg::SceneFeatures labSceneFeatures() {
    cg::SceneFeatures f;
    f.pointLights = false;
    f.emission = true;
    f.glossy = true;
    return f;
}

cg::Scene scaled(cg::Scene scene, double factor) {
    for (cg::Triangle& t : scene.triangles)
        for (glm::dvec3& p : t.p)
            p *= factor;
    scene.camera.position *= factor;
    scene.camera.target *= factor;
    scene.camera.zNear *= factor;
    scene.camera.zFar *= factor;
    return scene;
}

} // namespace lab32
