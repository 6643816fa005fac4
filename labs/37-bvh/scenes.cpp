// Lab 37-bvh (given): the procedural scenes and rays of scenes.h.
#include "scenes.h"

#include <cg/eye_ray.h>
#include <cg/rng.h>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

namespace accel {

Triangles bumpySphere(int triangles) {
    const int nv = std::max(2, int(std::lround(std::sqrt(std::max(triangles, 8) / 4.0))));
    const int nu = 2 * nv;
    const double pi = std::numbers::pi;
    auto at = [&](int i, int j) {
        const double phi = 2 * pi * i / nu, theta = pi * j / nv;
        const double bumps = 0.05 * std::sin(7 * phi) * std::sin(5 * theta) +
                             0.03 * std::sin(23 * phi + 1.0) * std::cos(17 * theta) +
                             0.02 * std::sin(61 * phi + 2.0) * std::sin(53 * theta + 0.5);
        const double r = 1.0 + bumps;
        return glm::vec3(float(r * std::sin(theta) * std::cos(phi)), float(r * std::cos(theta)),
                         float(r * std::sin(theta) * std::sin(phi)));
    };
    Triangles out;
    out.reserve(std::size_t(2 * nu * nv));
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            const glm::vec3 a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
            out.push_back({a, c, b});
            out.push_back({a, d, c});
        }
    return out;
}

Triangles randomTriangles(int n, float size, std::uint64_t seed) {
    cg::Rng rng(seed, 37);
    auto u = [&] { return 2.0f * rng.uniform() - 1.0f; };
    Triangles out;
    for (int k = 0; k < n; ++k) {
        const glm::vec3 c(u(), u(), u());
        out.push_back({c + size * glm::vec3(u(), u(), u()), c + size * glm::vec3(u(), u(), u()),
                       c + size * glm::vec3(u(), u(), u())});
    }
    return out;
}

std::vector<Ray> randomRays(int n, const Box& from, const Box& to, std::uint64_t seed) {
    cg::Rng rng(seed, 73);
    auto in = [&](const Box& b) {
        return b.lo + glm::vec3(rng.uniform(), rng.uniform(), rng.uniform()) * (b.hi - b.lo);
    };
    std::vector<Ray> rays;
    while (int(rays.size()) < n) {
        Ray r;
        r.origin = in(from);
        const glm::vec3 d = in(to)-r.origin;
        if (glm::length(d) == 0.0f) continue;
        r.direction = glm::normalize(d);
        rays.push_back(r);
    }
    return rays;
}

cg::Camera sphereCamera() {
    cg::Camera c;
    c.position = {0.6, 1.2, 3.6};
    c.target = {0.0, 0.0, 0.0};
    c.verticalFovDegrees = 40;
    return c;
}

std::vector<Ray> primaryRays(const cg::Camera& camera, int width, int height) {
    std::vector<Ray> rays;
    rays.reserve(std::size_t(width) * std::size_t(height));
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const cg::EyeRay e = cg::eyeRayThrough(camera, width, height, x + 0.5, y + 0.5);
            Ray r;
            r.origin = glm::vec3(e.origin);
            r.direction = glm::vec3(e.direction);
            rays.push_back(r);
        }
    return rays;
}

std::vector<Ray> diffuseRays(const Triangles& triangles, const std::vector<Ray>& primary,
                             const std::vector<std::optional<Hit>>& hits, std::uint64_t seed) {
    cg::Rng rng(seed, 11);
    std::vector<Ray> rays;
    for (std::size_t k = 0; k < primary.size() && k < hits.size(); ++k) {
        if (!hits[k]) continue;
        const Triangle& t = triangles[std::size_t(hits[k]->triangle)];
        glm::vec3 n = glm::cross(t.p1 - t.p0, t.p2 - t.p0);
        if (glm::length(n) == 0.0f) continue;
        n = glm::normalize(n);
        if (glm::dot(n, primary[k].direction) > 0) n = -n;
        // A frame around n, then a cosine-weighted direction (Malley's method).
        const glm::vec3 a = std::abs(n.x) > 0.5f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
        const glm::vec3 s = glm::normalize(glm::cross(a, n)), tt = glm::cross(n, s);
        const float r = std::sqrt(rng.uniform()),
                    phi = 2.0f * std::numbers::pi_v<float> * rng.uniform();
        const float z = std::sqrt(std::max(0.0f, 1.0f - r * r));
        Ray b;
        b.origin = primary[k].origin + hits[k]->t * primary[k].direction;
        b.direction = glm::normalize(r * std::cos(phi) * s + r * std::sin(phi) * tt + z * n);
        b.tMin = 1e-4f;
        rays.push_back(b);
    }
    return rays;
}

} // namespace accel
