// Lab 31-radiosity: the picture (given).
#include "picture.h"
#include "cg/error.h"
#include "cg/mesh.h"
#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace lab31 {

cg::Camera boxCamera() {
    cg::Camera c;
    c.position = {0.0, 1.0, 3.6};
    c.target = {0.0, 1.0, 0.0};
    c.verticalFovDegrees = 39.0;
    return c;
}

namespace {

// A corner's key: its position rounded to 1e-9 m, and its wall.
using CornerKey = std::tuple<long long, long long, long long, int>;
CornerKey keyOf(const glm::dvec3& p, Wall wall) {
    const auto q = [](double v) { return std::llround(v * 1e9); };
    return {q(p.x), q(p.y), q(p.z), int(wall)};
}

} // namespace

namespace {

// The mesh of the patches facing the camera, two triangles each, and the patch of each triangle.
cg::TriMesh facingMesh(const Box& box, const cg::Camera& camera, std::vector<int>& patchOf) {
    cg::TriMesh mesh;
    for (size_t i = 0; i < box.patches.size(); ++i) {
        const Patch& p = box.patches[i];
        if (glm::dot(p.normal(), camera.position - p.centre()) <= 0) continue;
        const int base = int(mesh.positions.size());
        mesh.positions.insert(mesh.positions.end(), {p.point(0, 0), p.point(1, 0), p.point(1, 1),
                                                     p.point(0, 1)});
        mesh.triangles.push_back({base, base + 1, base + 2});
        mesh.triangles.push_back({base, base + 2, base + 3});
        patchOf.insert(patchOf.end(), {int(i), int(i)});
    }
    return mesh;
}

} // namespace

cg::Image renderLampView(const Box& box, int width, int height) {
    const cg::Camera camera = boxCamera();
    std::vector<int> patchOf;
    const cg::TriMesh mesh = facingMesh(box, camera, patchOf);
    const std::vector<cg::MeshHit> hits = cg::meshHits(mesh, camera, width, height);
    std::vector<double> f(hits.size(), 0.0);
    double largest = 0;
    for (size_t k = 0; k < hits.size(); ++k) {
        const cg::MeshHit& hit = hits[k];
        if (hit.triangle < 0 || box.walls[patchOf[hit.triangle]] == Wall::Lamp) continue;
        const Patch& p = box.patches[patchOf[hit.triangle]];
        f[k] = pointToPatchFormFactor(hit.origin + hit.t * hit.direction, p.normal(),
                                      box.patches[0]);
        largest = std::max(largest, f[k]);
    }
    cg::Image image(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const double v = f[size_t(y) * width + x];
            image.setRgb(x, y, glm::vec3(float(largest > 0 ? v / largest : 0.0)));
        }
    return image;
}

cg::Camera orbitCamera(double yawDegrees, double pitchDegrees) {
    cg::Camera c = boxCamera();
    const double yaw = glm::radians(yawDegrees), pitch = glm::radians(pitchDegrees);
    const double d = glm::length(c.position - c.target);
    c.position = c.target + d * glm::dvec3(std::sin(yaw) * std::cos(pitch), std::sin(pitch),
                                           std::cos(yaw) * std::cos(pitch));
    return c;
}

cg::Image renderBox(const Box& box, const std::vector<glm::dvec3>& radiosity, int width,
                    int height, Shading shading, const cg::Camera& camera) {
    if (radiosity.size() != box.patches.size())
        throw cg::InputError("renderBox: " + std::to_string(radiosity.size()) +
                             " radiosities for " + std::to_string(box.patches.size()) + " patches");
    std::vector<int> patchOf; // per triangle
    const cg::TriMesh mesh = facingMesh(box, camera, patchOf);
    // Smooth: each corner the mean of the radiosities of its wall's patches that meet there (the
    // lamp, drawn flat, counts with none: its glare would smear into the ceiling).
    std::map<CornerKey, std::pair<glm::dvec3, int>> corners;
    if (shading == Shading::Smooth)
        for (size_t i = 0; i < box.patches.size(); ++i)
            if (box.walls[i] != Wall::Lamp)
                for (const auto& [s, t] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 1}}) {
                    auto& c = corners[keyOf(box.patches[i].point(s, t), box.walls[i])];
                    c.first += radiosity[i];
                    c.second += 1;
                }
    const auto cornerValue = [&](const Patch& p, Wall wall, double s, double t) {
        const auto& c = corners.at(keyOf(p.point(s, t), wall));
        return c.first / double(c.second);
    };
    cg::Image image(width, height);
    const std::vector<cg::MeshHit> hits = cg::meshHits(mesh, camera, width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const cg::MeshHit& hit = hits[size_t(y) * width + x];
            if (hit.triangle < 0) continue; // outside the box: black
            const int i = patchOf[hit.triangle];
            glm::dvec3 b = radiosity[i];
            if (shading == Shading::Smooth && box.walls[i] != Wall::Lamp) {
                const Patch& p = box.patches[i];
                const glm::dvec3 d = hit.origin + hit.t * hit.direction - p.corner;
                const double s = glm::clamp(glm::dot(d, p.edgeU) / glm::dot(p.edgeU, p.edgeU), 0.0, 1.0);
                const double t = glm::clamp(glm::dot(d, p.edgeV) / glm::dot(p.edgeV, p.edgeV), 0.0, 1.0);
                const Wall w = box.walls[i];
                b = (1 - s) * (1 - t) * cornerValue(p, w, 0, 0) + s * (1 - t) * cornerValue(p, w, 1, 0) +
                    s * t * cornerValue(p, w, 1, 1) + (1 - s) * t * cornerValue(p, w, 0, 1);
            }
            image.setRgb(x, y, glm::vec3(b / M_PI));
        }
    return image;
}

} // namespace lab31
