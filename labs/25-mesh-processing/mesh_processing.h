// Lab 25-mesh-processing (given): the declarations of the lab's tasks. A triangle mesh as a
// half-edge structure (§25.2.2) and what it tells about the surface (its one-rings, boundary
// loops, Euler characteristic and genus, §25.2.1-25.2.3); level of detail by edge collapse with
// the quadric error metric (§25.4); Laplacian smoothing and Laplacian (differential)
// coordinates, and a surface rebuilt from them with a few anchors moved (§25.5.3-25.5.4); and the
// order of the triangles for the vertex cache (§25.6.2).
//
// A mesh is cg::TriMesh (cg/mesh.h): positions, and triangles as three indices into them,
// counter-clockwise seen from the front.
#pragma once
#include "cg/mesh.h"
#include "cg/todo.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace mp {

using cg::TriMesh;

// ---------------------------------------------------------------- §25.2.2: half-edges

// A manifold triangle mesh, possibly with boundary, as half-edges. Half-edge 3 f + k runs along
// triangle f from its corner k to its corner k + 1 (mod 3), so triangle f owns half-edges 3 f,
// 3 f + 1 and 3 f + 2. The boundary half-edges come after them (numbered from 3 F up): one for
// each edge that only one triangle has, running the other way along it, with face -1, numbered
// in the order of their twins, linked by next and prev around its boundary loop (a hole is
// walked with the surface on its right).
// Every half-edge has a twin, the boundary ones too.
struct HalfEdgeMesh {
    int vertexCount = 0; // the positions, used or not
    int faceCount = 0;
    std::vector<int> to;       // per half-edge: the vertex it points to
    std::vector<int> twin;     // per half-edge: the one along the same edge the other way
    std::vector<int> next;     // per half-edge: the next one around its face (or boundary loop)
    std::vector<int> prev;     // per half-edge: the one before it around the same face or loop
    std::vector<int> face;     // per half-edge: its triangle, -1 for a boundary half-edge
    std::vector<int> outgoing; // per vertex: a half-edge leaving it; on the boundary, the
                               // boundary half-edge that leaves it; -1 for a vertex in no face
    int halfEdgeCount() const { return int(to.size()); }
    int from(int h) const { return to[std::size_t(prev[std::size_t(h)])]; }
    bool isBoundary(int h) const { return face[std::size_t(h)] < 0; }
};

// What buildHalfEdges refuses: a mesh that is not a manifold with boundary, or not oriented.
struct NotManifold : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

// Task 25.1 (§25.2.1-25.2.2): the half-edges of the mesh. Throws NotManifold whose message
// contains the reason and names the culprit, the checks made in this order (the first that
// fails is the one reported; an edge is named smaller index first, "2-7"):
//   "repeats a vertex"        a triangle with the same vertex twice ("triangle 4 repeats a vertex");
//   "used by N triangles"     an edge used by three or more ("edge 2-7 is used by 3 triangles"),
//                             looked for over all triangles before any direction is;
//   "the same direction"      two triangles run an edge the same way: one of them is turned over
//                             ("triangles 3 and 9 run edge 2-7 the same direction");
//   "bow-tie"                 a vertex whose triangles make two or more fans joined only at it
//                             ("vertex 5 is a bow-tie").
// Throws cg::InputError (cg::meshProblem) when an index names no position.
HalfEdgeMesh buildHalfEdges(const TriMesh& mesh);

// ---------------------------------------------------------------- §25.2.3: what it tells

// Task 25.2 (§25.2.2): the vertices joined to v, in order around it, clockwise seen from the
// front: it starts at the end of outgoing[v] (on the boundary the boundary half-edge, so the
// walk covers the whole fan) and after each half-edge h leaving v comes next(twin(h)), so that
// after neighbour x comes the y of the triangle (v, y, x). Each neighbour once; empty for a
// vertex in no triangle. (OpenMesh's vv_range walks the same way.)
std::vector<int> vertexRing(const HalfEdgeMesh& mesh, int v);

// Task 25.2 (§25.2.1): the boundary loops, each the vertices its boundary half-edges point to,
// in the order next walks them, starting at the smallest; the loops sorted by that vertex.
std::vector<std::vector<int>> boundaryLoops(const HalfEdgeMesh& mesh);

struct Topology {
    int vertices = 0;   // used by a triangle (a position no triangle uses is not counted)
    int edges = 0;
    int faces = 0;
    int boundaries = 0; // boundary loops
    int components = 0; // pieces joined through edges
    int euler = 0;      // V - E + F
    int genus = 0;      // handles: chi = 2 c - 2 g - b summed over the c components
};

// Task 25.2 (§25.2.1, §25.2.3): counts, the Euler characteristic and the genus.
Topology topology(const HalfEdgeMesh& mesh);

// ---------------------------------------------------------------- §25.4: quadric error metric

// A quadric is a symmetric 4x4 matrix Q: the error of moving a vertex to p is
// [p 1] Q [p 1]^T, the sum of squared distances to the planes it stands for.

// Task 25.3 (§25.4): the quadric of the plane through triangle (p0, p1, p2) times its area:
// with the unit normal n and d = -n.p0, Q = area * [n d]^T [n d]. A flat triangle (no normal)
// gives 0.
glm::dmat4 faceQuadric(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2);

// Task 25.3 (§25.4): each vertex's quadric, the sum of the faceQuadric of every triangle at it.
std::vector<glm::dmat4> vertexQuadrics(const TriMesh& mesh);

// Task 25.3 (§25.4): the error of a point under a quadric, [p 1] Q [p 1]^T.
double quadricError(const glm::dmat4& q, const glm::dvec3& p);

struct Collapse {
    double cost = 0;       // quadricError(qa + qb, position)
    glm::dvec3 position{}; // where the merged vertex goes
};

// Task 25.3 (§25.4): the cost of collapsing the edge (a, b) whose ends have quadrics qa and qb:
// the point minimizing the summed quadric, from the 3x3 system its gradient gives; when that
// system is singular (|det| <= 1e-12 times the cube of its largest entry, or no entry at all),
// the best of pa, pb and their midpoint (the first of them on a tie).
Collapse collapseCost(const glm::dmat4& qa, const glm::dmat4& qb, const glm::dvec3& pa,
                      const glm::dvec3& pb);

struct Simplified {
    TriMesh mesh;      // what is left, the unused positions dropped (the others in order)
    int collapses = 0; // edges collapsed
    double maxCost = 0; // the largest cost of a collapse done
};

// Task 25.4 (§25.4, §25.4.1): collapses edges until at most `targetTriangles` triangles are
// left or no edge may collapse. Each step collapses, of the edges that may collapse now, the one
// of least collapseCost (the vertex quadrics summed as vertices merge; a tie goes to the smaller
// pair (a, b), a < b): b merges into a, which moves to the cost's position and keeps the sum of
// both quadrics. (A priority queue with stale entries skipped gives this order, so long as every
// edge whose cost or whose neighbourhood a collapse changed is queued again; costs that are
// equal in exact arithmetic may still come out in another order from other arithmetic, which
// is why the results are graded by their distance to the original, not by a picture.) A
// collapse is refused (and the next cheapest tried) when
//   the link condition fails: the vertices joined to both a and b must be exactly the third
//     corners of the edge's triangles; when there are two, c and d, the triangles (a, c, d) and
//     (b, c, d) may not both exist (a tetrahedron stays whole); an edge of two triangles may not
//     join two boundary vertices (the surface would pinch there);
//   nothing would be left: the edge's triangles are all the triangles at a and b (a lone
//     triangle stays);
//   a fold: a triangle at a or b that stays would turn over or become flat at the new position
//     (the dot product of its normal after with its normal before is <= 0).
// Each triangle keeps its orientation. The mesh must be a manifold (buildHalfEdges; throws
// NotManifold).
Simplified simplifyQem(const TriMesh& mesh, int targetTriangles);

// ---------------------------------------------------------------- §25.5.3-25.5.4: Laplacians

enum class Weights { Uniform, Cotangent };

// One entry of a sparse matrix (the given solver.h hands such lists to Eigen).
struct Entry {
    int row = 0, col = 0;
    double value = 0;
};

// Task 25.5 (§25.5.3): the Laplacian as entries, one row per vertex: row i has 1 at (i, i) and
// -w_ij / sum_k w_ik at (i, j) for each neighbour j, so that L p at i is p_i minus the weighted
// average of its neighbours. Uniform: w_ij = 1. Cotangent: w_ij = cot(alpha) + cot(beta), the
// angles opposite edge ij in its two triangles (one on a boundary edge). A vertex in no
// triangle, or whose weights sum to 0, has a row of its own 1 only. One entry per (row, col),
// sorted by row, then column.
std::vector<Entry> laplacianMatrix(const HalfEdgeMesh& mesh, const std::vector<glm::dvec3>& p,
                                   Weights weights);

// Task 25.5 (§25.5.3): the differential coordinates delta = L p, one per vertex.
std::vector<glm::dvec3> differentialCoordinates(const std::vector<Entry>& laplacian,
                                                const std::vector<glm::dvec3>& p);

// Task 25.5 (§25.5.3-25.5.4): `iterations` steps of p_i <- p_i - lambda delta_i, the Laplacian
// made again from the positions at each step; boundary vertices stay where they are.
std::vector<glm::dvec3> smooth(const HalfEdgeMesh& mesh, std::vector<glm::dvec3> p,
                               Weights weights, double lambda, int iterations);

struct Anchor {
    int vertex = 0;
    glm::dvec3 position{};
};

// Task 25.6 (§25.5.4): the positions whose Laplacian (laplacianMatrix of `rest` with `weights`,
// its weights those of the rest shape) is closest to `delta` while each anchor is held near its
// position: the least-squares solution of [L; w A] x = [delta; w a], A picking the anchored
// vertices, for each coordinate, solved by solveLeastSquares (solver.h). Throws
// std::invalid_argument with no anchors.
std::vector<glm::dvec3> reconstruct(const HalfEdgeMesh& mesh, const std::vector<glm::dvec3>& rest,
                                    Weights weights, const std::vector<glm::dvec3>& delta,
                                    const std::vector<Anchor>& anchors, double anchorWeight);

// ---------------------------------------------------------------- §25.6.2: the vertex cache

// Task 25.7 (§25.6.2): the average cache miss ratio (vertices transformed per triangle) of the
// triangles drawn in this order through a FIFO cache of `cacheSize` vertices: a vertex not among
// the last cacheSize vertices put in is a miss, is transformed and goes in (the oldest falls
// out); a hit changes nothing. 0 for no triangles.
double acmr(const std::vector<glm::ivec3>& triangles, int vertexCount, int cacheSize);

// Task 25.8 (§25.6.2): the same triangles (each as given, corners unchanged) in an order with
// fewer misses in that cache: Tipsify (Sander, Nehab and Barczak 2007), or another ordering that
// does as well.
std::vector<glm::ivec3> reorderForCache(const std::vector<glm::ivec3>& triangles, int vertexCount,
                                        int cacheSize);

} // namespace mp
