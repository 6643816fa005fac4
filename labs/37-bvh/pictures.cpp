// Lab 37-bvh (given): the shaded picture and the heat map of pictures.h.
#include "pictures.h"
#include "scenes.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace accel {

cg::Image shadedPicture(const RayQuery& query, const Triangles& triangles, const cg::Camera& camera,
                        int width, int height) {
    const std::vector<Ray> rays = primaryRays(camera, width, height);
    cg::Image image(width, height, 3, 1.0f);
    const glm::vec3 albedo(0.80f, 0.62f, 0.42f);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const Ray& r = rays[std::size_t(y) * std::size_t(width) + std::size_t(x)];
            TraceStats stats;
            const std::optional<Hit> h = query.closestHit(r, stats);
            if (!h) continue;
            const Triangle& t = triangles.at(std::size_t(h->triangle));
            const glm::vec3 n = glm::cross(t.p1 - t.p0, t.p2 - t.p0);
            const float len = glm::length(n);
            const float c = len > 0 ? std::abs(glm::dot(n / len, r.direction)) : 0.0f;
            image.setRgb(x, y, (0.15f + 0.85f * c) * albedo);
        }
    return image;
}

namespace {

// The heat ramp: black, blue, red, yellow, white at 0, 1/4, 1/2, 3/4, 1.
glm::vec3 ramp(double s) {
    const glm::vec3 stops[5] = {
        {0, 0, 0}, {0.05f, 0.1f, 0.6f}, {0.8f, 0.1f, 0.1f}, {1.0f, 0.85f, 0.1f}, {1, 1, 1}};
    s = std::clamp(s, 0.0, 1.0) * 4;
    const int k = std::min(3, int(s));
    const float f = float(s - k);
    return stops[k] * (1 - f) + stops[k + 1] * f;
}

} // namespace

cg::Image heatMap(const RayQuery& query, const cg::Camera& camera, int width, int height,
                  double* meanWork) {
    const std::vector<Ray> rays = primaryRays(camera, width, height);
    cg::Image image(width, height, 3, 0.0f);
    double total = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            TraceStats stats;
            query.closestHit(rays[std::size_t(y) * std::size_t(width) + std::size_t(x)], stats);
            const double work = double(stats.nodesVisited + stats.trianglesTested);
            total += work;
            image.setRgb(x, y, ramp(work / kHeatMax));
        }
    if (meanWork) *meanWork = total / std::max(1, width * height);
    return image;
}

} // namespace accel
