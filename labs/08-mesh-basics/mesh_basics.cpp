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
    CG_TODO("Task 08.1: the vertices in an odd number of segments");
}

// Task 08.2 (§8.3): each triangle's three sides as (smaller, larger, direction), sorted, so that
// the uses of one edge lie together.
std::vector<EdgeUse> edgeUses(const TriMesh& mesh) {
    CG_TODO("Task 08.2: every edge once, with its uses each way");
}

// Task 08.2 (§8.3.1): an edge one triangle uses, directed as that triangle runs.
std::vector<glm::ivec2> boundaryEdges(const TriMesh& mesh) {
    CG_TODO("Task 08.2: the edges one triangle uses, directed as it runs");
}

// Task 08.3 (§8.3.1): V - E + F, with E the distinct edges.
int eulerCharacteristic(const TriMesh& mesh) {
    CG_TODO("Task 08.3: V - E + F");
}

// Task 08.3 (§8.3.1): follow each boundary edge to the one leaving its head.
std::vector<std::vector<int>> boundaryLoops(const TriMesh& mesh) {
    CG_TODO("Task 08.3: the boundary edges chained into loops");
}

// Task 08.4 (§8.3.1-8.3.2): the edges from their uses; a vertex's fans as the connected pieces
// of its link, the graph of the far sides (x, y) of its triangles (v, x, y).
MeshReport checkMesh(const TriMesh& mesh) {
    CG_TODO("Task 08.4: non-manifold edges and vertices, misoriented edges, isolated vertices");
}

// Task 08.5 (§8.3.3): the sides sorted by edge, as in Task 08.2; an edge with exactly two sides
// joins their triangles.
std::vector<glm::ivec3> triangleNeighbours(const TriMesh& mesh) {
    CG_TODO("Task 08.5: the triangle across each edge");
}

// Task 08.6 (§8.3.5): the link condition with the boundary as a vertex of its own (-1), the fold
// test at `to`, then the edit.
EditResult collapseEdge(TriMesh& mesh, int a, int b, glm::dvec3 to) {
    CG_TODO("Task 08.6: the edge collapse, with the link condition and the fold test");
}

// Task 08.7 (§8.3.6): find the two triangles, check the new diagonal, replace them in place.
EditResult swapEdge(TriMesh& mesh, int a, int b) {
    CG_TODO("Task 08.7: the edge swap, with its checks");
}

} // namespace mb
