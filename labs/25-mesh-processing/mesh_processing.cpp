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
    CG_TODO("Task 25.1: the half-edges, twins on the boundary, non-manifold input refused");
}

// ---------------------------------------------------------------- Task 25.2

// Task 25.2 (§25.2.2): from outgoing[v], next(twin(h)) is the next half-edge leaving v.
std::vector<int> vertexRing(const HalfEdgeMesh& mesh, int v) {
    CG_TODO("Task 25.2: the one-ring of a vertex");
}

// Task 25.2 (§25.2.1): follow next from each boundary half-edge not yet seen.
std::vector<std::vector<int>> boundaryLoops(const HalfEdgeMesh& mesh) {
    CG_TODO("Task 25.2: the boundary loops");
}

// Task 25.2 (§25.2.1, §25.2.3): V - E + F, components by union-find across interior edges,
// g = (2 c - chi - b) / 2.
Topology topology(const HalfEdgeMesh& mesh) {
    CG_TODO("Task 25.2: V, E, F, boundaries, components, Euler characteristic, genus");
}

// ---------------------------------------------------------------- Task 25.3

// Task 25.3 (§25.4): the plane [n d] of the triangle, its outer product times the area.
glm::dmat4 faceQuadric(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2) {
    CG_TODO("Task 25.3: the quadric of a triangle's plane");
}

// Task 25.3 (§25.4): add each triangle's quadric to its three corners.
std::vector<glm::dmat4> vertexQuadrics(const TriMesh& mesh) {
    CG_TODO("Task 25.3: the sum of the face quadrics at each vertex");
}

// Task 25.3 (§25.4): [p 1] Q [p 1]^T.
double quadricError(const glm::dmat4& q, const glm::dvec3& p) {
    CG_TODO("Task 25.3: the error of a point under a quadric");
}

// Task 25.3 (§25.4): solve the 3x3 block against the last column; fall back to a, b, midpoint.
Collapse collapseCost(const glm::dmat4& qa, const glm::dmat4& qb, const glm::dvec3& pa,
                      const glm::dvec3& pb) {
    CG_TODO("Task 25.3: the cost and position of an edge collapse");
}

// ---------------------------------------------------------------- Task 25.4

// Task 25.4 (§25.4, §25.4.1): a priority queue of edges by cost, entries made stale by a
// collapse skipped; the link condition and the fold check before each collapse.
Simplified simplifyQem(const TriMesh& mesh, int targetTriangles) {
    CG_TODO("Task 25.4: edge collapses in cost order to a triangle budget");
}

// ---------------------------------------------------------------- Task 25.5

// Task 25.5 (§25.5.3): walk each vertex's outgoing half-edges; the cotangents of the angles
// opposite the edge in the triangles on both sides.
std::vector<Entry> laplacianMatrix(const HalfEdgeMesh& mesh, const std::vector<glm::dvec3>& p,
                                   Weights weights) {
    CG_TODO("Task 25.5: the uniform or cotangent Laplacian as sparse entries");
}

// Task 25.5 (§25.5.3): the sparse product L p.
std::vector<glm::dvec3> differentialCoordinates(const std::vector<Entry>& laplacian,
                                                const std::vector<glm::dvec3>& p) {
    CG_TODO("Task 25.5: the differential coordinates L p");
}

// Task 25.5 (§25.5.3-25.5.4): the Laplacian from the current positions at every step.
std::vector<glm::dvec3> smooth(const HalfEdgeMesh& mesh, std::vector<glm::dvec3> p,
                               Weights weights, double lambda, int iterations) {
    CG_TODO("Task 25.5: explicit Laplacian smoothing, boundary fixed");
}

// ---------------------------------------------------------------- Task 25.6

// Task 25.6 (§25.5.4): the Laplacian rows, then one row per anchor; solveLeastSquares.
std::vector<glm::dvec3> reconstruct(const HalfEdgeMesh& mesh, const std::vector<glm::dvec3>& rest,
                                    Weights weights, const std::vector<glm::dvec3>& delta,
                                    const std::vector<Anchor>& anchors, double anchorWeight) {
    CG_TODO("Task 25.6: the positions from differential coordinates and anchors");
}

// ---------------------------------------------------------------- Task 25.7

// Task 25.7 (§25.6.2): a time of entry per vertex instead of a queue.
double acmr(const std::vector<glm::ivec3>& triangles, int vertexCount, int cacheSize) {
    CG_TODO("Task 25.7: the average cache miss ratio of a FIFO cache");
}

// ---------------------------------------------------------------- Task 25.8

// Task 25.8 (§25.6.2): Tipsify: fan around a vertex, then move to the fan's vertex that stays
// in the cache through its remaining triangles and has been there longest, or a dead end from
// the stack, or the next live vertex.
std::vector<glm::ivec3> reorderForCache(const std::vector<glm::ivec3>& triangles, int vertexCount,
                                        int cacheSize) {
    CG_TODO("Task 25.8: a triangle order for the vertex cache");
}

} // namespace mp
