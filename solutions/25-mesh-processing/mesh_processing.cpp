// Lab 25-mesh-processing: your file. Book chapter 25, "Meshes" (§25.2-25.6).
//
// Tasks, in order (handouts/25-mesh-processing.md has the details and the pictures):
//   25.1 buildHalfEdges            half-edges with twins on the boundary; non-manifold input refused
//   25.2 vertexRing, boundaryLoops, one-rings, boundary loops, Euler characteristic and genus
//        topology
//   25.3 faceQuadric, vertexQuadrics, the quadric error metric and an edge's cost and position
//        quadricError, collapseCost
//   25.4 simplifyQem               edge collapses in cost order to a triangle budget
//   25.5 laplacianMatrix,          uniform and cotangent Laplacians, differential coordinates,
//        differentialCoordinates,  smoothing
//        smooth
//   25.6 reconstruct               a surface from its differential coordinates and anchors
//   25.7 acmr                      the average cache miss ratio of a FIFO vertex cache
//   25.8 reorderForCache           a triangle order for that cache (Tipsify)
//
// mesh_processing.h says what each function must return. The standard library's containers and
// algorithms are yours to use; solver.h's solveLeastSquares does the sparse solve of Task 25.6.
// Each CG_TODO throws "not implemented" until you replace it.
#include "mesh_processing.h"
#include "solver.h"

#include "cg/error.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <set>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>

namespace mp {

namespace {

// A triangle's normal, not normalized (twice its area long): zero for a flat one.
[[maybe_unused]] glm::dvec3 areaNormal(const glm::dvec3& p, const glm::dvec3& q,
                                       const glm::dvec3& r) {
    return glm::cross(q - p, r - p);
}

[[maybe_unused]] bool has(const glm::ivec3& t, int v) { return t.x == v || t.y == v || t.z == v; }

// A directed edge (from, to) as one 64-bit key.
[[maybe_unused]] std::uint64_t key(int from, int to) {
    return (std::uint64_t(std::uint32_t(from)) << 32) | std::uint32_t(to);
}

[[maybe_unused]] std::string edgeName(int a, int b) {
    return std::to_string(std::min(a, b)) + "-" + std::to_string(std::max(a, b));
}

} // namespace

// ---------------------------------------------------------------- Task 25.1

// Task 25.1 (§25.2.2): count each edge's uses, then one half-edge per triangle side keyed by
// (from, to); a side with no twin gets a boundary half-edge; chain those round their loops; walk
// each vertex's fan to find a bow-tie.
HalfEdgeMesh buildHalfEdges(const TriMesh& mesh) {
    const std::string problem = cg::meshProblem(mesh);
    if (!problem.empty()) throw cg::InputError(problem);
    HalfEdgeMesh h;
    h.vertexCount = int(mesh.positions.size());
    h.faceCount = int(mesh.triangles.size());
    const int F = h.faceCount;
    // Each edge's uses first: three or more is refused before any direction is looked at.
    std::map<std::pair<int, int>, int> uses;
    for (int f = 0; f < F; ++f) {
        const glm::ivec3 t = mesh.triangles[std::size_t(f)];
        if (t.x == t.y || t.y == t.z || t.z == t.x)
            throw NotManifold("triangle " + std::to_string(f) + " repeats a vertex");
        for (int k = 0; k < 3; ++k) ++uses[std::minmax(t[k], t[(k + 1) % 3])];
    }
    for (const auto& [e, n] : uses)
        if (n > 2)
            throw NotManifold("edge " + edgeName(e.first, e.second) + " is used by " +
                              std::to_string(n) + " triangles");
    std::unordered_map<std::uint64_t, int> directed;
    for (int f = 0; f < F; ++f) {
        const glm::ivec3 t = mesh.triangles[std::size_t(f)];
        for (int k = 0; k < 3; ++k) {
            const int a = t[k], b = t[(k + 1) % 3], e = 3 * f + k;
            const auto [it, fresh] = directed.emplace(key(a, b), e);
            if (!fresh)
                throw NotManifold("triangles " + std::to_string(it->second / 3) + " and " +
                                  std::to_string(f) + " run edge " + edgeName(a, b) +
                                  " the same direction (one of them is turned over)");
            h.to.push_back(b);
            h.face.push_back(f);
            h.next.push_back(3 * f + (k + 1) % 3);
            h.prev.push_back(3 * f + (k + 2) % 3);
        }
    }
    h.twin.assign(std::size_t(3 * F), -1);
    h.outgoing.assign(std::size_t(h.vertexCount), -1);
    std::vector<int> boundaryOut(std::size_t(h.vertexCount), -1);
    for (int e = 0; e < 3 * F; ++e) {
        const int a = h.to[std::size_t(h.prev[std::size_t(e)])], b = h.to[std::size_t(e)];
        if (h.outgoing[std::size_t(a)] < 0) h.outgoing[std::size_t(a)] = e;
        const auto it = directed.find(key(b, a));
        if (it != directed.end()) {
            h.twin[std::size_t(e)] = it->second;
            continue;
        }
        // A boundary half-edge b -> a, the twin of e.
        const int g = h.halfEdgeCount();
        h.to.push_back(a);
        h.face.push_back(-1);
        h.twin.push_back(e);
        h.next.push_back(-1);
        h.prev.push_back(-1);
        h.twin[std::size_t(e)] = g;
        if (boundaryOut[std::size_t(b)] >= 0)
            throw NotManifold("vertex " + std::to_string(b) +
                              " is a bow-tie: two boundary edges leave it");
        boundaryOut[std::size_t(b)] = g;
    }
    // Boundary half-edges in loops: the one that arrives at a is followed by the one leaving a.
    for (int g = 3 * F; g < h.halfEdgeCount(); ++g) {
        const int n = boundaryOut[std::size_t(h.to[std::size_t(g)])];
        h.next[std::size_t(g)] = n;
        h.prev[std::size_t(n)] = g;
    }
    for (int v = 0; v < int(boundaryOut.size()); ++v)
        if (boundaryOut[std::size_t(v)] >= 0) h.outgoing[std::size_t(v)] = boundaryOut[std::size_t(v)];
    // Every vertex's triangles must be one fan: the walk around it from outgoing meets them all.
    std::vector<int> corners(std::size_t(h.vertexCount), 0);
    for (const glm::ivec3& tri : mesh.triangles)
        for (int k = 0; k < 3; ++k) ++corners[std::size_t(tri[k])];
    for (int v = 0; v < int(corners.size()); ++v) {
        const int start = h.outgoing[std::size_t(v)];
        if (start < 0) continue;
        int seen = 0, e = start;
        do {
            seen += h.face[std::size_t(e)] >= 0;
            e = h.next[std::size_t(h.twin[std::size_t(e)])];
        } while (e != start && seen <= corners[std::size_t(v)]);
        if (seen != corners[std::size_t(v)])
            throw NotManifold("vertex " + std::to_string(v) +
                              " is a bow-tie: its triangles make more than one fan");
    }
    return h;
}

// ---------------------------------------------------------------- Task 25.2

// Task 25.2 (§25.2.2): from outgoing[v], next(twin(h)) is the next half-edge leaving v.
std::vector<int> vertexRing(const HalfEdgeMesh& mesh, int v) {
    std::vector<int> ring;
    const int start = mesh.outgoing[std::size_t(v)];
    if (start < 0) return ring;
    int e = start;
    do {
        ring.push_back(mesh.to[std::size_t(e)]);
        e = mesh.next[std::size_t(mesh.twin[std::size_t(e)])];
    } while (e != start);
    return ring;
}

// Task 25.2 (§25.2.1): follow next from each boundary half-edge not yet seen.
std::vector<std::vector<int>> boundaryLoops(const HalfEdgeMesh& mesh) {
    std::vector<std::vector<int>> loops;
    std::vector<char> seen(std::size_t(mesh.halfEdgeCount()), 0);
    for (int g = 0; g < mesh.halfEdgeCount(); ++g) {
        if (!mesh.isBoundary(g) || seen[std::size_t(g)]) continue;
        std::vector<int> loop;
        for (int e = g; !seen[std::size_t(e)]; e = mesh.next[std::size_t(e)]) {
            seen[std::size_t(e)] = 1;
            loop.push_back(mesh.to[std::size_t(e)]);
        }
        std::rotate(loop.begin(), std::min_element(loop.begin(), loop.end()), loop.end());
        loops.push_back(loop);
    }
    std::sort(loops.begin(), loops.end());
    return loops;
}

// Task 25.2 (§25.2.1, §25.2.3): V - E + F, components by union-find across interior edges,
// g = (2 c - chi - b) / 2.
Topology topology(const HalfEdgeMesh& mesh) {
    Topology t;
    for (int e : mesh.outgoing) t.vertices += e >= 0;
    t.edges = mesh.halfEdgeCount() / 2;
    t.faces = mesh.faceCount;
    t.boundaries = int(boundaryLoops(mesh).size());
    t.euler = t.vertices - t.edges + t.faces;
    // Components: faces joined across their interior edges (union-find).
    std::vector<int> parent(std::size_t(mesh.faceCount));
    std::iota(parent.begin(), parent.end(), 0);
    std::function<int(int)> root = [&](int f) {
        while (parent[std::size_t(f)] != f) f = parent[std::size_t(f)] = parent[std::size_t(parent[std::size_t(f)])];
        return f;
    };
    for (int e = 0; e < 3 * mesh.faceCount; ++e) {
        const int g = mesh.twin[std::size_t(e)];
        if (mesh.face[std::size_t(g)] >= 0) parent[std::size_t(root(e / 3))] = root(mesh.face[std::size_t(g)]);
    }
    for (int f = 0; f < mesh.faceCount; ++f) t.components += root(f) == f;
    t.genus = (2 * t.components - t.euler - t.boundaries) / 2;
    return t;
}

// ---------------------------------------------------------------- Task 25.3

// Task 25.3 (§25.4): the plane [n d] of the triangle, its outer product times the area.
glm::dmat4 faceQuadric(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2) {
    glm::dvec3 n = areaNormal(p0, p1, p2);
    const double length = glm::length(n);
    if (!(length > 0)) return glm::dmat4(0.0);
    n /= length;
    const glm::dvec4 plane(n, -glm::dot(n, p0));
    const double area = 0.5 * length;
    glm::dmat4 q(0.0);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) q[c][r] = area * plane[c] * plane[r];
    return q;
}

// Task 25.3 (§25.4): add each triangle's quadric to its three corners.
std::vector<glm::dmat4> vertexQuadrics(const TriMesh& mesh) {
    std::vector<glm::dmat4> q(mesh.positions.size(), glm::dmat4(0.0));
    for (const glm::ivec3& tri : mesh.triangles) {
        const glm::dmat4 f = faceQuadric(mesh.positions[std::size_t(tri.x)], mesh.positions[std::size_t(tri.y)],
                                         mesh.positions[std::size_t(tri.z)]);
        for (int k = 0; k < 3; ++k) q[std::size_t(tri[k])] += f;
    }
    return q;
}

// Task 25.3 (§25.4): [p 1] Q [p 1]^T.
double quadricError(const glm::dmat4& q, const glm::dvec3& p) {
    const glm::dvec4 v(p, 1.0);
    return glm::dot(v, q * v);
}

// Task 25.3 (§25.4): solve the 3x3 block against the last column; fall back to a, b, midpoint.
Collapse collapseCost(const glm::dmat4& qa, const glm::dmat4& qb, const glm::dvec3& pa,
                      const glm::dvec3& pb) {
    const glm::dmat4 q = qa + qb;
    const glm::dmat3 a(q);
    const glm::dvec3 b(q[3]);
    double largest = 0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) largest = std::max(largest, std::abs(a[c][r]));
    const double det = glm::determinant(a);
    if (largest > 0 && std::abs(det) > 1e-12 * largest * largest * largest) {
        const glm::dvec3 p = glm::inverse(a) * -b;
        return {quadricError(q, p), p};
    }
    Collapse best{quadricError(q, pa), pa};
    for (const glm::dvec3& p : {pb, 0.5 * (pa + pb)}) {
        const double e = quadricError(q, p);
        if (e < best.cost) best = {e, p};
    }
    return best;
}

// ---------------------------------------------------------------- Task 25.4

// Task 25.4 (§25.4, §25.4.1): a priority queue of edges by cost, entries made stale by a
// collapse skipped; the link condition and the fold check before each collapse.
Simplified simplifyQem(const TriMesh& mesh, int targetTriangles) {
    buildHalfEdges(mesh); // throws NotManifold
    std::vector<glm::dvec3> p = mesh.positions;
    std::vector<glm::ivec3> tris = mesh.triangles;
    std::vector<char> alive(tris.size(), 1);
    std::vector<glm::dmat4> q = vertexQuadrics(mesh);
    std::vector<std::vector<int>> faces(p.size()); // each vertex's live triangles
    for (std::size_t f = 0; f < tris.size(); ++f)
        for (int k = 0; k < 3; ++k) faces[std::size_t(tris[f][k])].push_back(int(f));
    std::vector<int> version(p.size(), 0);
    long live = long(tris.size());

    auto neighbours = [&](int v) {
        std::vector<int> n;
        for (int f : faces[std::size_t(v)])
            for (int k = 0; k < 3; ++k)
                if (tris[std::size_t(f)][k] != v) n.push_back(tris[std::size_t(f)][k]);
        std::sort(n.begin(), n.end());
        n.erase(std::unique(n.begin(), n.end()), n.end());
        return n;
    };
    auto edgeFaces = [&](int a, int b) {
        std::vector<int> out;
        for (int f : faces[std::size_t(a)])
            if (has(tris[std::size_t(f)], b)) out.push_back(f);
        return out;
    };
    auto onBoundary = [&](int v) {
        for (int x : neighbours(v))
            if (edgeFaces(v, x).size() == 1) return true;
        return false;
    };
    auto faceExists = [&](int a, int b, int c) {
        for (int f : faces[std::size_t(a)])
            if (has(tris[std::size_t(f)], b) && has(tris[std::size_t(f)], c)) return true;
        return false;
    };

    using Item = std::tuple<double, int, int, int, int>; // cost, a, b, version of a, of b
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
    auto push = [&](int a, int b) {
        if (a > b) std::swap(a, b);
        const Collapse c = collapseCost(q[std::size_t(a)], q[std::size_t(b)], p[std::size_t(a)], p[std::size_t(b)]);
        heap.emplace(c.cost, a, b, version[std::size_t(a)], version[std::size_t(b)]);
    };
    for (std::size_t v = 0; v < p.size(); ++v)
        for (int x : neighbours(int(v)))
            if (int(v) < x) push(int(v), x);

    Simplified out;
    while (live > targetTriangles && !heap.empty()) {
        const auto [cost, a, b, va, vb] = heap.top();
        heap.pop();
        if (va != version[std::size_t(a)] || vb != version[std::size_t(b)]) continue; // stale
        const std::vector<int> shared = edgeFaces(a, b);
        if (shared.empty()) continue;
        // The link condition.
        std::vector<int> third;
        for (int f : shared)
            for (int k = 0; k < 3; ++k) {
                const int x = tris[std::size_t(f)][k];
                if (x != a && x != b) third.push_back(x);
            }
        std::sort(third.begin(), third.end());
        const std::vector<int> na = neighbours(a), nb = neighbours(b);
        std::vector<int> common;
        std::set_intersection(na.begin(), na.end(), nb.begin(), nb.end(), std::back_inserter(common));
        if (common != third) continue;
        if (third.size() == 2 && faceExists(a, third[0], third[1]) && faceExists(b, third[0], third[1]))
            continue; // a tetrahedron would fold flat
        if (shared.size() == 2 && onBoundary(a) && onBoundary(b)) continue;
        std::set<int> around(faces[std::size_t(a)].begin(), faces[std::size_t(a)].end());
        around.insert(faces[std::size_t(b)].begin(), faces[std::size_t(b)].end());
        if (around.size() == shared.size()) continue; // nothing would be left of this piece
        // The fold check at the new position.
        const Collapse c = collapseCost(q[std::size_t(a)], q[std::size_t(b)], p[std::size_t(a)], p[std::size_t(b)]);
        bool folds = false;
        for (int f : around) {
            if (std::find(shared.begin(), shared.end(), f) != shared.end()) continue;
            const glm::ivec3 t = tris[std::size_t(f)];
            glm::dvec3 corner[3];
            for (int k = 0; k < 3; ++k)
                corner[k] = t[k] == a || t[k] == b ? c.position : p[std::size_t(t[k])];
            const glm::dvec3 before = areaNormal(p[std::size_t(t.x)], p[std::size_t(t.y)], p[std::size_t(t.z)]);
            const glm::dvec3 after = areaNormal(corner[0], corner[1], corner[2]);
            if (glm::dot(before, after) <= 0) {
                folds = true;
                break;
            }
        }
        if (folds) continue;
        // Collapse b into a.
        for (int f : shared) {
            alive[std::size_t(f)] = 0;
            --live;
            for (int k = 0; k < 3; ++k) {
                std::vector<int>& list = faces[std::size_t(tris[std::size_t(f)][k])];
                list.erase(std::remove(list.begin(), list.end(), f), list.end());
            }
        }
        for (int f : faces[std::size_t(b)]) {
            for (int k = 0; k < 3; ++k)
                if (tris[std::size_t(f)][k] == b) tris[std::size_t(f)][k] = a;
            faces[std::size_t(a)].push_back(f);
        }
        faces[std::size_t(b)].clear();
        p[std::size_t(a)] = c.position;
        q[std::size_t(a)] += q[std::size_t(b)];
        ++version[std::size_t(b)];
        ++out.collapses;
        out.maxCost = std::max(out.maxCost, cost);
        // Every edge at a and at its neighbours is looked at again (their link may have changed).
        const std::vector<int> ring = neighbours(a);
        ++version[std::size_t(a)];
        for (int x : ring) ++version[std::size_t(x)];
        for (int x : ring) {
            push(a, x);
            for (int y : neighbours(x))
                if (y != a) push(x, y);
        }
    }
    // What is left, unused positions dropped.
    std::vector<int> index(p.size(), -1);
    for (std::size_t f = 0; f < tris.size(); ++f)
        if (alive[f])
            for (int k = 0; k < 3; ++k) index[std::size_t(tris[f][k])] = 0;
    for (std::size_t v = 0; v < p.size(); ++v)
        if (index[v] == 0) {
            index[v] = int(out.mesh.positions.size());
            out.mesh.positions.push_back(p[v]);
        }
    for (std::size_t f = 0; f < tris.size(); ++f)
        if (alive[f])
            out.mesh.triangles.emplace_back(index[std::size_t(tris[f].x)], index[std::size_t(tris[f].y)],
                                            index[std::size_t(tris[f].z)]);
    return out;
}

// ---------------------------------------------------------------- Task 25.5

// Task 25.5 (§25.5.3): walk each vertex's outgoing half-edges; the cotangents of the angles
// opposite the edge in the triangles on both sides.
std::vector<Entry> laplacianMatrix(const HalfEdgeMesh& mesh, const std::vector<glm::dvec3>& p,
                                   Weights weights) {
    // The cotangent of the angle at corner k of the triangle, opposite the edge (i, j).
    auto cotAt = [&](int k, int i, int j) {
        const glm::dvec3 u = p[std::size_t(i)] - p[std::size_t(k)], v = p[std::size_t(j)] - p[std::size_t(k)];
        const double s = glm::length(glm::cross(u, v));
        return s > 0 ? glm::dot(u, v) / s : 0.0;
    };
    std::vector<Entry> out;
    for (int i = 0; i < mesh.vertexCount; ++i) {
        std::map<int, double> w;
        const int start = mesh.outgoing[std::size_t(i)];
        if (start >= 0) {
            int e = start;
            do {
                const int j = mesh.to[std::size_t(e)];
                double wij = 1.0;
                if (weights == Weights::Cotangent) {
                    wij = 0.0;
                    for (int g : {e, mesh.twin[std::size_t(e)]})
                        if (!mesh.isBoundary(g)) wij += cotAt(mesh.to[std::size_t(mesh.next[std::size_t(g)])], i, j);
                }
                w[j] += wij;
                e = mesh.next[std::size_t(mesh.twin[std::size_t(e)])];
            } while (e != start);
        }
        double sum = 0;
        for (const auto& [j, wij] : w) sum += wij;
        std::map<int, double> row{{i, 1.0}};
        if (sum != 0)
            for (const auto& [j, wij] : w) row[j] -= wij / sum;
        for (const auto& [j, value] : row) out.push_back({i, j, value});
    }
    return out;
}

// Task 25.5 (§25.5.3): the sparse product L p.
std::vector<glm::dvec3> differentialCoordinates(const std::vector<Entry>& laplacian,
                                                const std::vector<glm::dvec3>& p) {
    std::vector<glm::dvec3> delta(p.size(), glm::dvec3(0.0));
    for (const Entry& e : laplacian) delta[std::size_t(e.row)] += e.value * p[std::size_t(e.col)];
    return delta;
}

// Task 25.5 (§25.5.3-25.5.4): the Laplacian from the current positions at every step.
std::vector<glm::dvec3> smooth(const HalfEdgeMesh& mesh, std::vector<glm::dvec3> p,
                               Weights weights, double lambda, int iterations) {
    for (int it = 0; it < iterations; ++it) {
        const std::vector<glm::dvec3> delta =
            differentialCoordinates(laplacianMatrix(mesh, p, weights), p);
        for (int v = 0; v < mesh.vertexCount; ++v) {
            const int e = mesh.outgoing[std::size_t(v)];
            if (e < 0 || mesh.isBoundary(e)) continue;
            p[std::size_t(v)] -= lambda * delta[std::size_t(v)];
        }
    }
    return p;
}

// ---------------------------------------------------------------- Task 25.6

// Task 25.6 (§25.5.4): the Laplacian rows, then one row per anchor; solveLeastSquares.
std::vector<glm::dvec3> reconstruct(const HalfEdgeMesh& mesh, const std::vector<glm::dvec3>& rest,
                                    Weights weights, const std::vector<glm::dvec3>& delta,
                                    const std::vector<Anchor>& anchors, double anchorWeight) {
    if (anchors.empty()) throw std::invalid_argument("reconstruct: no anchors");
    std::vector<Entry> a = laplacianMatrix(mesh, rest, weights);
    std::vector<glm::dvec3> b = delta;
    b.resize(std::size_t(mesh.vertexCount), glm::dvec3(0.0));
    for (std::size_t k = 0; k < anchors.size(); ++k) {
        a.push_back({mesh.vertexCount + int(k), anchors[k].vertex, anchorWeight});
        b.push_back(anchorWeight * anchors[k].position);
    }
    return solveLeastSquares(mesh.vertexCount + int(anchors.size()), mesh.vertexCount, a, b);
}

// ---------------------------------------------------------------- Task 25.7

// Task 25.7 (§25.6.2): a time of entry per vertex instead of a queue.
double acmr(const std::vector<glm::ivec3>& triangles, int vertexCount, int cacheSize) {
    if (triangles.empty()) return 0.0;
    // Each vertex's time of entry; a vertex is in the cache while fewer than cacheSize others
    // have gone in after it.
    std::vector<long> entered(std::size_t(vertexCount), std::numeric_limits<long>::min() / 2);
    long clock = 0, misses = 0;
    for (const glm::ivec3& t : triangles)
        for (int k = 0; k < 3; ++k) {
            long& when = entered[std::size_t(t[k])];
            if (clock - when >= cacheSize) {
                ++misses;
                when = ++clock;
            }
        }
    return double(misses) / double(triangles.size());
}

// ---------------------------------------------------------------- Task 25.8

// Task 25.8 (§25.6.2): Tipsify: fan around a vertex, then move to the fan's vertex that stays
// in the cache through its remaining triangles and has been there longest, or a dead end from
// the stack, or the next live vertex.
std::vector<glm::ivec3> reorderForCache(const std::vector<glm::ivec3>& triangles, int vertexCount,
                                        int cacheSize) {
    // Tipsify: fan around a vertex, emitting its triangles not yet emitted; then, of the fan's
    // vertices with triangles left, the one longest in the cache among those still in it after
    // their triangles are drawn (age + 2 * left <= cacheSize).
    const std::size_t V = std::size_t(vertexCount);
    std::vector<std::vector<int>> at(V);
    for (std::size_t t = 0; t < triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) at[std::size_t(triangles[t][k])].push_back(int(t));
    std::vector<int> left(V), when(V, 0);
    for (std::size_t v = 0; v < V; ++v) left[v] = int(at[v].size());
    std::vector<char> emitted(triangles.size(), 0);
    std::vector<int> deadEnds, candidates, mark(V, -1);
    std::vector<glm::ivec3> order;
    int clock = cacheSize + 1, cursor = 0, fan = -1;
    auto nextLive = [&]() {
        while (!deadEnds.empty()) {
            const int d = deadEnds.back();
            deadEnds.pop_back();
            if (left[std::size_t(d)] > 0) return d;
        }
        while (cursor < vertexCount) {
            if (left[std::size_t(cursor)] > 0) return cursor;
            ++cursor;
        }
        return -1;
    };
    fan = nextLive();
    int round = 0;
    while (fan >= 0) {
        candidates.clear();
        ++round;
        for (int t : at[std::size_t(fan)]) {
            if (emitted[std::size_t(t)]) continue;
            emitted[std::size_t(t)] = 1;
            order.push_back(triangles[std::size_t(t)]);
            for (int k = 0; k < 3; ++k) {
                const int v = triangles[std::size_t(t)][k];
                deadEnds.push_back(v);
                if (mark[std::size_t(v)] != round) {
                    mark[std::size_t(v)] = round;
                    candidates.push_back(v);
                }
                --left[std::size_t(v)];
                if (clock - when[std::size_t(v)] > cacheSize) when[std::size_t(v)] = clock++;
            }
        }
        int best = -1, bestPriority = -1;
        for (int v : candidates) {
            if (left[std::size_t(v)] <= 0) continue;
            int priority = 0;
            if (clock - when[std::size_t(v)] + 2 * left[std::size_t(v)] <= cacheSize)
                priority = clock - when[std::size_t(v)];
            if (priority > bestPriority) {
                bestPriority = priority;
                best = v;
            }
        }
        fan = best >= 0 ? best : nextLive();
    }
    return order;
}

} // namespace mp
