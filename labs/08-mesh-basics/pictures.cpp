// Lab 08-mesh-basics (given): pictures.h says what each function draws or does.
#include "pictures.h"
#include "cg/error.h"
#include "cg/progress.h"

#include <algorithm>
#include <glm/geometric.hpp>
#include <set>
#include <utility>

namespace mb {

Polyline polylineFromFile(const cg::MeshFile& file, const std::string& path) {
    if (file.polylines.empty()) throw cg::InputError(path + ": no polyline ('l' lines) in the file");
    Polyline line;
    for (const glm::dvec3& p : file.mesh.positions) line.points.emplace_back(p.x, p.y);
    for (const std::vector<int>& chain : file.polylines)
        for (std::size_t k = 0; k + 1 < chain.size(); ++k)
            line.segments.emplace_back(chain[k], chain[k + 1]);
    return line;
}

cg::Canvas polylinePicture(const Polyline& line, const std::vector<int>& boundary) {
    constexpr float kMm = 4.0f; // per unit of the polyline's coordinates
    glm::dvec2 lo(1e300), hi(-1e300);
    for (const glm::dvec2& p : line.points) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    if (line.points.empty()) lo = hi = glm::dvec2(0.0);
    const glm::dvec2 margin(2.0);
    lo -= margin;
    hi += margin;
    cg::Canvas c(float(hi.x - lo.x) * kMm, float(hi.y - lo.y) * kMm);
    c.grid(kMm, 5);
    auto at = [&](int v) { return glm::vec2((line.points[std::size_t(v)] - lo) * double(kMm)); };
    for (const glm::ivec2& s : line.segments) c.segment(at(s.x), at(s.y), glm::vec3(0.0f), 0.5f);
    for (std::size_t v = 0; v < line.points.size(); ++v)
        c.dot(at(int(v)), 0.7f, glm::vec3(0.45f));
    for (int v : boundary)
        if (v >= 0 && std::size_t(v) < line.points.size())
            c.dot(at(v), 1.6f, glm::vec3(0.85f, 0.1f, 0.1f));
    return c;
}

cg::Camera meshCamera(const TriMesh& mesh) {
    // From the side the mesh is thinnest along (a sheet from above, a cut ball into its cut),
    // tilted a little so that height shows.
    glm::dvec3 lo, hi;
    cg::meshBounds(mesh, lo, hi);
    const glm::dvec3 size = hi - lo;
    const int k = size.x <= size.y && size.x <= size.z ? 0 : size.y <= size.z ? 1 : 2;
    glm::dvec3 direction(0.0);
    direction[k] = 1.6;
    direction[(k + 1) % 3] = 0.3;
    direction[(k + 2) % 3] = -0.55;
    return cg::frameMesh(mesh, direction);
}

cg::Image meshPicture(const TriMesh& mesh, const cg::Camera& camera,
                      const std::vector<glm::ivec2>& marked, int size) {
    cg::MeshPicture style;
    style.width = style.height = size;
    if (!marked.empty()) {
        std::set<std::pair<int, int>> edges;
        for (const glm::ivec2& e : marked) edges.insert(std::minmax(e.x, e.y));
        style.markedEdges.assign(mesh.triangles.size(), 0);
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
            for (int k = 0; k < 3; ++k)
                if (edges.count(std::minmax(mesh.triangles[t][k], mesh.triangles[t][(k + 1) % 3])))
                    style.markedEdges[t] |= std::uint8_t(1u << k);
    }
    return cg::renderMesh(mesh, camera, style);
}

int simplify(TriMesh& mesh, double keep, bool quiet) {
    const std::size_t target = std::size_t(keep * double(mesh.triangles.size()));
    const long total = long(mesh.triangles.size() - std::min(target, mesh.triangles.size()));
    cg::Progress progress("collapsing edges", total, quiet);
    int collapsed = 0;
    bool any = true;
    while (mesh.triangles.size() > target && any) {
        // The edges by length; the first that may collapse does, and the list is made again
        // (the collapse renumbers the vertices).
        std::vector<std::pair<double, glm::ivec2>> edges;
        for (const EdgeUse& e : edgeUses(mesh))
            edges.push_back({glm::distance(mesh.positions[std::size_t(e.a)],
                                           mesh.positions[std::size_t(e.b)]),
                             glm::ivec2(e.a, e.b)});
        std::sort(edges.begin(), edges.end(), [](const auto& p, const auto& q) {
            return p.first != q.first ? p.first < q.first
                                      : std::make_pair(p.second.x, p.second.y) <
                                            std::make_pair(q.second.x, q.second.y);
        });
        any = false;
        for (const auto& [length, e] : edges) {
            const glm::dvec3 mid =
                0.5 * (mesh.positions[std::size_t(e.x)] + mesh.positions[std::size_t(e.y)]);
            const std::size_t before = mesh.triangles.size();
            if (collapseEdge(mesh, e.x, e.y, mid).done) {
                ++collapsed;
                progress.advance(long(before - std::min(before, mesh.triangles.size())));
                any = true;
                break;
            }
        }
    }
    return collapsed;
}

int swapToShorter(TriMesh& mesh) {
    int swapped = 0;
    for (bool any = true; any;) {
        any = false;
        for (const EdgeUse& e : edgeUses(mesh)) {
            if (e.forward != 1 || e.backward != 1) continue;
            // The two corners off the edge: the new edge's ends.
            int c = -1, d = -1;
            for (const glm::ivec3& t : mesh.triangles)
                for (int k = 0; k < 3; ++k) {
                    if (t[k] == e.a && t[(k + 1) % 3] == e.b) c = t[(k + 2) % 3];
                    if (t[k] == e.b && t[(k + 1) % 3] == e.a) d = t[(k + 2) % 3];
                }
            if (c < 0 || d < 0) continue;
            const auto& p = mesh.positions;
            const double now = glm::distance(p[std::size_t(e.a)], p[std::size_t(e.b)]);
            const double then = glm::distance(p[std::size_t(c)], p[std::size_t(d)]);
            if (then < now * (1 - 1e-9) && swapEdge(mesh, e.a, e.b).done) {
                ++swapped;
                any = true;
            }
        }
    }
    return swapped;
}

} // namespace mb
