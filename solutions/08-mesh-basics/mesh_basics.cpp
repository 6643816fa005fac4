// Lab 08-mesh-basics: your file. Book chapter 8, "A Simple Way to Describe Shape in 2D and 3D"
// (§8.2-8.3).
//
// Tasks, in order (handouts/08-mesh-basics.md has the details and the pictures):
//   08.1 polylineBoundary          the boundary of a 1D mesh: vertices in an odd number of segments
//   08.2 edgeUses, boundaryEdges   every edge once with its uses; the edges used once
//   08.3 eulerCharacteristic,      V - E + F; the boundary as closed loops
//        boundaryLoops
//   08.4 checkMesh                 non-manifold edges and vertices, misoriented edges, isolated
//                                  vertices
//   08.5 triangleNeighbours        each triangle's neighbour across each edge
//   08.6 collapseEdge              merge an edge's ends, refused where the mesh would break or fold
//   08.7 swapEdge                  the other diagonal of two triangles, refused where it would fold
//
// mesh_basics.h says what each function must return. The standard library's sort, maps and sets
// are yours to use. Each CG_TODO throws "not implemented" until you replace it.
#include "mesh_basics.h"

#include <algorithm>
#include <array>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>
#include <glm/geometric.hpp>

namespace mb {

namespace {

// A triangle's normal, not normalized (twice its area long): zero for a flat one.
[[maybe_unused]] glm::dvec3 areaNormal(const glm::dvec3& p, const glm::dvec3& q,
                                       const glm::dvec3& r) {
    return glm::cross(q - p, r - p);
}

[[maybe_unused]] bool has(const glm::ivec3& t, int v) { return t.x == v || t.y == v || t.z == v; }

// Where a triangle runs from `from` to `to` (corner k to k + 1), or -1.
[[maybe_unused]] int runs(const glm::ivec3& t, int from, int to) {
    for (int k = 0; k < 3; ++k)
        if (t[k] == from && t[(k + 1) % 3] == to) return k;
    return -1;
}

} // namespace

// Task 08.1 (§8.2.1): count the segments at each point; the odd ones are the boundary.
std::vector<int> polylineBoundary(const Polyline& line) {
    std::vector<int> count(line.points.size(), 0);
    for (const glm::ivec2& s : line.segments) {
        ++count.at(std::size_t(s.x));
        ++count.at(std::size_t(s.y));
    }
    std::vector<int> boundary;
    for (std::size_t v = 0; v < count.size(); ++v)
        if (count[v] % 2 == 1) boundary.push_back(int(v));
    return boundary;
}

// Task 08.2 (§8.3): each triangle's three sides as (smaller, larger, direction), sorted, so that
// the uses of one edge lie together.
std::vector<EdgeUse> edgeUses(const TriMesh& mesh) {
    std::vector<std::array<int, 3>> sides; // a < b, 1 when the side runs a -> b
    sides.reserve(3 * mesh.triangles.size());
    for (const glm::ivec3& f : mesh.triangles)
        for (int k = 0; k < 3; ++k) {
            const int i = f[k], j = f[(k + 1) % 3];
            sides.push_back({std::min(i, j), std::max(i, j), i < j ? 1 : 0});
        }
    std::sort(sides.begin(), sides.end());
    std::vector<EdgeUse> edges;
    for (const auto& [a, b, forward] : sides) {
        if (edges.empty() || edges.back().a != a || edges.back().b != b) edges.push_back({a, b, 0, 0});
        (forward ? edges.back().forward : edges.back().backward) += 1;
    }
    return edges;
}

// Task 08.2 (§8.3.1): an edge one triangle uses, directed as that triangle runs.
std::vector<glm::ivec2> boundaryEdges(const TriMesh& mesh) {
    std::vector<glm::ivec2> boundary;
    for (const EdgeUse& edge : edgeUses(mesh))
        if (edge.uses() == 1)
            boundary.push_back(edge.forward ? glm::ivec2(edge.a, edge.b) : glm::ivec2(edge.b, edge.a));
    std::sort(boundary.begin(), boundary.end(), [](const glm::ivec2& u, const glm::ivec2& w) {
        return u.x < w.x || (u.x == w.x && u.y < w.y);
    });
    return boundary;
}

// Task 08.3 (§8.3.1): V - E + F, with E the distinct edges.
int eulerCharacteristic(const TriMesh& mesh) {
    const int edges = int(edgeUses(mesh).size());
    return int(mesh.positions.size()) - edges + int(mesh.triangles.size());
}

// Task 08.3 (§8.3.1): follow each boundary edge to the one leaving its head.
std::vector<std::vector<int>> boundaryLoops(const TriMesh& mesh) {
    std::vector<int> next(mesh.positions.size(), -1);
    for (const glm::ivec2& e : boundaryEdges(mesh)) {
        if (next[std::size_t(e.x)] != -1)
            throw std::invalid_argument("vertex " + std::to_string(e.x) +
                                        " has two or more outgoing boundary edges (a bow-tie)");
        next[std::size_t(e.x)] = e.y;
    }
    std::vector<bool> seen(next.size(), false);
    std::vector<std::vector<int>> loops;
    for (std::size_t start = 0; start < next.size(); ++start) {
        if (next[start] == -1 || seen[start]) continue;
        std::vector<int> loop;
        int v = int(start);
        do {
            if (v == -1 || seen[std::size_t(v)])
                throw std::invalid_argument("the boundary through vertex " +
                                            std::to_string(loop.back()) +
                                            " does not close (a triangle turned over?)");
            seen[std::size_t(v)] = true;
            loop.push_back(v);
            v = next[std::size_t(v)];
        } while (v != int(start));
        loops.push_back(loop);
    }
    return loops;
}

// Task 08.4 (§8.3.1-8.3.2): the edges from their uses; a vertex's fans as the connected pieces
// of its link, the graph of the far sides (x, y) of its triangles (v, x, y).
MeshReport checkMesh(const TriMesh& mesh) {
    MeshReport report;
    for (const EdgeUse& edge : edgeUses(mesh)) {
        if (edge.uses() > 2)
            report.nonmanifoldEdges.emplace_back(edge.a, edge.b);
        else if (edge.forward > 1 || edge.backward > 1)
            report.misorientedEdges.emplace_back(edge.a, edge.b);
    }
    std::vector<std::vector<glm::ivec2>> link(mesh.positions.size());
    for (const glm::ivec3& f : mesh.triangles)
        for (int k = 0; k < 3; ++k)
            link[std::size_t(f[k])].emplace_back(f[(k + 1) % 3], f[(k + 2) % 3]);
    for (std::size_t v = 0; v < link.size(); ++v) {
        if (link[v].empty()) {
            report.isolatedVertices.push_back(int(v));
            continue;
        }
        std::map<int, int> parent; // union-find over the link's vertices
        auto find = [&parent](int x) {
            while (parent[x] != x) x = parent[x] = parent[parent[x]];
            return x;
        };
        for (const glm::ivec2& s : link[v]) {
            parent.emplace(s.x, s.x);
            parent.emplace(s.y, s.y);
            parent[find(s.x)] = find(s.y);
        }
        int pieces = 0;
        for (auto& [x, p] : parent)
            if (find(x) == x) ++pieces;
        if (pieces > 1) report.nonmanifoldVertices.push_back(int(v));
    }
    return report;
}

// Task 08.5 (§8.3.3): the sides sorted by edge, as in Task 08.2; an edge with exactly two sides
// joins their triangles.
std::vector<glm::ivec3> triangleNeighbours(const TriMesh& mesh) {
    std::vector<std::array<int, 4>> sides; // a < b, triangle, corner
    for (std::size_t face = 0; face < mesh.triangles.size(); ++face)
        for (int k = 0; k < 3; ++k) {
            const int i = mesh.triangles[face][k], j = mesh.triangles[face][(k + 1) % 3];
            sides.push_back({std::min(i, j), std::max(i, j), int(face), k});
        }
    std::sort(sides.begin(), sides.end());
    std::vector<glm::ivec3> across(mesh.triangles.size(), glm::ivec3(-1));
    for (std::size_t s = 0; s < sides.size();) {
        std::size_t e = s;
        while (e < sides.size() && sides[e][0] == sides[s][0] && sides[e][1] == sides[s][1]) ++e;
        if (e - s == 2) {
            across[std::size_t(sides[s][2])][sides[s][3]] = sides[s + 1][2];
            across[std::size_t(sides[s + 1][2])][sides[s + 1][3]] = sides[s][2];
        }
        s = e;
    }
    return across;
}

// Task 08.6 (§8.3.5): the link condition with the boundary as a vertex of its own (-1), the fold
// test at `to`, then the edit.
EditResult collapseEdge(TriMesh& mesh, int a, int b, glm::dvec3 to) {
    const int n = int(mesh.positions.size());
    if (a < 0 || b < 0 || a >= n || b >= n || a == b) return {false, "not an edge"};
    constexpr int kBoundary = -1;
    std::vector<int> opposite; // third corners of the edge's triangles, with repeats
    for (const glm::ivec3& f : mesh.triangles)
        if (has(f, a) && has(f, b)) opposite.push_back(f.x + f.y + f.z - a - b);
    if (opposite.empty()) return {false, "not an edge"};
    // Each end's neighbours and link edges, the boundary included.
    std::map<std::pair<int, int>, int> uses;
    for (const glm::ivec3& f : mesh.triangles)
        for (int k = 0; k < 3; ++k)
            ++uses[std::minmax(f[k], f[(k + 1) % 3])];
    auto linkOf = [&](int v, std::vector<int>& ring, std::vector<std::pair<int, int>>& sides) {
        for (const glm::ivec3& f : mesh.triangles)
            for (int k = 0; k < 3; ++k)
                if (f[k] == v) {
                    const int x = f[(k + 1) % 3], y = f[(k + 2) % 3];
                    ring.push_back(x);
                    ring.push_back(y);
                    sides.push_back(std::minmax(x, y));
                    for (int z : {x, y})
                        if (uses[std::minmax(v, z)] == 1) {
                            ring.push_back(kBoundary);
                            sides.push_back(std::minmax(z, kBoundary));
                        }
                }
        std::sort(ring.begin(), ring.end());
        ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
        std::sort(sides.begin(), sides.end());
        sides.erase(std::unique(sides.begin(), sides.end()), sides.end());
    };
    std::vector<int> ringA, ringB, common;
    std::vector<std::pair<int, int>> sidesA, sidesB, commonSides;
    linkOf(a, ringA, sidesA);
    linkOf(b, ringB, sidesB);
    std::set_intersection(ringA.begin(), ringA.end(), ringB.begin(), ringB.end(),
                          std::back_inserter(common));
    std::set_intersection(sidesA.begin(), sidesA.end(), sidesB.begin(), sidesB.end(),
                          std::back_inserter(commonSides));
    if (opposite.size() == 1) opposite.push_back(kBoundary);
    std::sort(opposite.begin(), opposite.end());
    if (common != opposite || !commonSides.empty())
        return {false, "the link condition fails: the collapse would leave a non-manifold mesh"};
    // Fold: each remaining triangle at a or b keeps the side its normal points to.
    for (std::size_t face = 0; face < mesh.triangles.size(); ++face) {
        const glm::ivec3 tri = mesh.triangles[face];
        if ((has(tri, a) && has(tri, b)) || !(has(tri, a) || has(tri, b))) continue;
        glm::dvec3 before[3], after[3];
        for (int k = 0; k < 3; ++k) {
            before[k] = mesh.positions[std::size_t(tri[k])];
            after[k] = tri[k] == a || tri[k] == b ? to : before[k];
        }
        const glm::dvec3 n0 = areaNormal(before[0], before[1], before[2]);
        const glm::dvec3 n1 = areaNormal(after[0], after[1], after[2]);
        if (!(glm::dot(n0, n1) > 0.0))
            return {false, "triangle " + std::to_string(face) + " would fold over (or go flat)"};
    }
    // The edit: move a, drop the edge's triangles, rename b to a, remove b.
    mesh.positions[std::size_t(a)] = to;
    std::vector<glm::ivec3> kept;
    for (glm::ivec3 t : mesh.triangles) {
        if (has(t, a) && has(t, b)) continue;
        for (int k = 0; k < 3; ++k) {
            if (t[k] == b) t[k] = a;
            if (t[k] > b) --t[k];
        }
        kept.push_back(t);
    }
    mesh.triangles = kept;
    mesh.positions.erase(mesh.positions.begin() + b);
    mesh.drawnEdges.clear();
    return {true, ""};
}

// Task 08.7 (§8.3.6): find the two triangles, check the new diagonal, replace them in place.
EditResult swapEdge(TriMesh& mesh, int a, int b) {
    int first = -1, second = -1, uses = 0;
    for (std::size_t face = 0; face < mesh.triangles.size(); ++face) {
        const glm::ivec3& tri = mesh.triangles[face];
        if (runs(tri, a, b) >= 0) {
            first = first == -1 ? int(face) : -2;
            ++uses;
        } else if (runs(tri, b, a) >= 0) {
            second = second == -1 ? int(face) : -2;
            ++uses;
        }
    }
    if (uses != 2 || first < 0 || second < 0) return {false, "not an interior edge"};
    const glm::ivec3 t1 = mesh.triangles[std::size_t(first)];
    const glm::ivec3 t2 = mesh.triangles[std::size_t(second)];
    const int c = t1.x + t1.y + t1.z - a - b, d = t2.x + t2.y + t2.z - a - b;
    if (c == d) return {false, "c and d are already an edge"};
    for (const glm::ivec3& f : mesh.triangles)
        if (has(f, c) && has(f, d)) return {false, "c and d are already an edge"};
    const auto& p = mesh.positions;
    auto at = [&p](int v) { return p[std::size_t(v)]; };
    const glm::dvec3 n1 = areaNormal(at(a), at(b), at(c)), n2 = areaNormal(at(b), at(a), at(d));
    const glm::dvec3 old = glm::length(n1) > 0 && glm::length(n2) > 0
                               ? n1 / glm::length(n1) + n2 / glm::length(n2)
                               : n1 + n2;
    const glm::dvec3 m1 = areaNormal(at(c), at(a), at(d)), m2 = areaNormal(at(d), at(b), at(c));
    if (!(glm::dot(m1, old) > 0.0) || !(glm::dot(m2, old) > 0.0))
        return {false, "a new triangle would fold over (the quadrilateral is not convex)"};
    mesh.triangles[std::size_t(first)] = glm::ivec3(c, a, d);
    mesh.triangles[std::size_t(second)] = glm::ivec3(d, b, c);
    mesh.drawnEdges.clear();
    return {true, ""};
}

} // namespace mb
