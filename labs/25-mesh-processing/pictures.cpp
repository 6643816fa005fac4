// Lab 25-mesh-processing (given): pictures.h says what each function draws.
#include "pictures.h"
#include "shapes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>

namespace mp {

cg::Camera meshCamera(const TriMesh& mesh) {
    // frameMesh fits the box's bounding sphere; a round mesh fills much less of it than an
    // elongated one, so the fill grows with the diagonal over the longest side (1.47 for a cube).
    glm::dvec3 lo, hi;
    cg::meshBounds(mesh, lo, hi);
    const glm::dvec3 size = hi - lo;
    const double longest = std::max({size.x, size.y, size.z});
    const double fill = longest > 0 ? 0.85 * glm::length(size) / longest : 0.85;
    return cg::frameMesh(mesh, {0.35, -1.6, 0.9}, 30.0, fill);
}

cg::Image meshPicture(const TriMesh& mesh, const cg::Camera& camera, int size) {
    cg::MeshPicture style;
    style.width = style.height = size;
    return cg::renderMesh(mesh, camera, style);
}

namespace {

glm::vec3 ramp(double t) {
    // Blue, cyan, green, yellow, red.
    const glm::vec3 stops[5] = {{0.10f, 0.20f, 0.90f}, {0.05f, 0.75f, 0.85f}, {0.15f, 0.75f, 0.20f},
                                {0.95f, 0.85f, 0.10f}, {0.90f, 0.15f, 0.10f}};
    const double x = std::clamp(t, 0.0, 1.0) * 4.0;
    const int i = std::min(3, int(x));
    const float f = float(x - i);
    return stops[i] * (1.0f - f) + stops[i + 1] * f;
}

} // namespace

cg::Image orderPicture(const TriMesh& mesh, const std::vector<glm::ivec3>& order,
                       const cg::Camera& camera, int size) {
    // Where each triangle of the mesh comes in the order (matched by its corners).
    std::vector<double> when(mesh.triangles.size(), 0.0);
    {
        std::vector<std::pair<std::array<int, 3>, std::size_t>> own;
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
            own.push_back({{mesh.triangles[t].x, mesh.triangles[t].y, mesh.triangles[t].z}, t});
        std::sort(own.begin(), own.end());
        for (std::size_t k = 0; k < order.size(); ++k) {
            const std::array<int, 3> key{order[k].x, order[k].y, order[k].z};
            const auto it = std::lower_bound(own.begin(), own.end(), std::make_pair(key, std::size_t(0)));
            if (it != own.end() && it->first == key)
                when[it->second] = order.size() > 1 ? double(k) / double(order.size() - 1) : 0.0;
        }
    }
    const std::vector<cg::MeshHit> hits = cg::meshHits(mesh, camera, size, size);
    cg::Image image(size, size, 3, 1.0f);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const cg::MeshHit& h = hits[std::size_t(y * size + x)];
            if (h.triangle < 0) continue;
            const glm::ivec3 t = mesh.triangles[std::size_t(h.triangle)];
            const glm::dvec3 n = glm::normalize(glm::cross(
                mesh.positions[std::size_t(t.y)] - mesh.positions[std::size_t(t.x)],
                mesh.positions[std::size_t(t.z)] - mesh.positions[std::size_t(t.x)]));
            const float shade = float(std::abs(glm::dot(n, h.direction))) * 0.85f + 0.15f;
            image.setRgb(x, y, ramp(when[std::size_t(h.triangle)]) * shade);
        }
    return image;
}

cg::Image lodPicture(const TriMesh& mesh, int size) {
    const cg::Camera camera = meshCamera(mesh);
    const int n = int(mesh.triangles.size());
    return sideBySide({meshPicture(mesh, camera, size),
                       meshPicture(simplifyQem(mesh, n / 10).mesh, camera, size),
                       meshPicture(simplifyQem(mesh, n / 100).mesh, camera, size)});
}

TriMesh noisySphere() { return withNoise(bumpySphere(3), 0.03, 7); }

cg::Image smoothPicture(int size) {
    const TriMesh noisy = noisySphere();
    const HalfEdgeMesh h = buildHalfEdges(noisy);
    const cg::Camera camera = meshCamera(noisy);
    std::vector<cg::Image> panels{meshPicture(noisy, camera, size)};
    for (Weights w : {Weights::Uniform, Weights::Cotangent}) {
        TriMesh m = noisy;
        m.positions = smooth(h, noisy.positions, w, 0.5, 10);
        panels.push_back(meshPicture(m, camera, size));
    }
    return sideBySide(panels);
}

TriMesh rippledSheet() {
    TriMesh m = grid(24, 8);
    for (glm::dvec3& p : m.positions) p.z = 0.25 * std::sin(1.3 * p.x) * std::cos(1.1 * p.y);
    return m;
}

std::vector<Anchor> bendAnchors(const TriMesh& sheet) {
    std::vector<Anchor> anchors;
    for (std::size_t v = 0; v < sheet.positions.size(); ++v) {
        const glm::dvec3 p = sheet.positions[v];
        if (p.x == 0.0 || p.x == 24.0) anchors.push_back({int(v), p});
        if (p.x == 12.0) anchors.push_back({int(v), p + glm::dvec3(0.0, 0.0, 5.0)});
    }
    return anchors;
}

cg::Image deformPicture(int size) {
    const TriMesh sheet = rippledSheet();
    const HalfEdgeMesh h = buildHalfEdges(sheet);
    const std::vector<glm::dvec3> delta =
        differentialCoordinates(laplacianMatrix(h, sheet.positions, Weights::Cotangent), sheet.positions);
    TriMesh bent = sheet;
    bent.positions = reconstruct(h, sheet.positions, Weights::Cotangent, delta, bendAnchors(sheet), 1.0);
    TriMesh both = bent; // frame both with one camera
    for (const glm::dvec3& p : sheet.positions) both.positions.push_back(p);
    const cg::Camera camera = cg::frameMesh(both, {0.25, -1.5, 0.7}, 30.0, 1.05);
    return sideBySide({meshPicture(sheet, camera, size), meshPicture(bent, camera, size)});
}

cg::Image cachePicture(int cacheSize, int size) {
    const TriMesh m = bumpySphere(3);
    const cg::Camera camera = meshCamera(m);
    return sideBySide({orderPicture(m, m.triangles, camera, size),
                       orderPicture(m, reorderForCache(m.triangles, int(m.positions.size()), cacheSize),
                                    camera, size)});
}

} // namespace mp
