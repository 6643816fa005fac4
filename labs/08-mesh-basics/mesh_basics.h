// Lab 08-mesh-basics (given): the declarations of the lab's tasks. Meshes in 2D and 3D
// (§8.2-8.3): the boundary of a polyline, the edges of an indexed triangle mesh and how often
// each is used, its boundary and Euler characteristic, whether it is a manifold and oriented, the
// triangles' neighbours, and two edits, the edge collapse and the edge swap.
//
// A mesh is cg::TriMesh (cg/mesh.h): positions, and triangles as three indices into them,
// counter-clockwise seen from the front. Nothing here assumes the mesh is a manifold: the tasks
// are how to find out.
#pragma once
#include "cg/mesh.h"
#include "cg/todo.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

namespace mb {

using cg::TriMesh;

// ---------------------------------------------------------------- §8.2: 1D meshes

// A 1D mesh (§8.2.2): points, and segments as pairs of indices into them.
struct Polyline {
    std::vector<glm::dvec2> points;
    std::vector<glm::ivec2> segments;
};

// Task 08.1 (§8.2.1): the boundary of a 1D mesh, the vertices that are in an odd number of
// segments (an endpoint of an open chain is in one; a vertex where three chains meet, in three),
// in increasing order. A closed loop has none; a point in no segment is not on the boundary.
std::vector<int> polylineBoundary(const Polyline& line);

// ---------------------------------------------------------------- §8.3: the edges

// One edge of a triangle mesh: the vertex pair a < b and the triangles that use it, by the
// direction they run along it. Triangle (i, j, k) runs i -> j, j -> k and k -> i.
struct EdgeUse {
    int a = 0, b = 0;  // a < b
    int forward = 0;   // triangles that run a -> b
    int backward = 0;  // triangles that run b -> a
    int uses() const { return forward + backward; }
};

// Task 08.2 (§8.3): every edge of the mesh once, sorted by (a, b), with its uses. An edge is
// an unordered pair: (3, 1) and (1, 3) are the same edge, used in opposite directions.
std::vector<EdgeUse> edgeUses(const TriMesh& mesh);

// Task 08.2 (§8.3.1): the boundary edges, those used by exactly one triangle, each directed as
// that triangle runs along it (from, to), sorted.
std::vector<glm::ivec2> boundaryEdges(const TriMesh& mesh);

// ---------------------------------------------------------------- §8.3.1: what a mesh is

// Task 08.3 (§8.3.1): V - E + F, every position counted as a vertex (used or not), every edge
// once, every triangle as a face. 2 for a sphere, 0 for a torus, 1 for a disk.
int eulerCharacteristic(const TriMesh& mesh);

// Task 08.3 (§8.3.1): the boundary as closed loops of vertex indices, each loop following its
// boundary edges' directions and starting at its smallest vertex, the loops sorted by that
// vertex. Throws std::invalid_argument naming the vertex when one has two or more outgoing
// boundary edges (a bow-tie: its loops cannot be told apart there).
std::vector<std::vector<int>> boundaryLoops(const TriMesh& mesh);

// What checkMesh finds. Each list is sorted; an edge is (a, b) with a < b.
struct MeshReport {
    std::vector<glm::ivec2> nonmanifoldEdges; // used by three or more triangles (§8.3.2)
    std::vector<glm::ivec2> misorientedEdges; // run the same way by two triangles: one of them
                                              // is turned over (§8.3.1, orientation)
    std::vector<int> nonmanifoldVertices;     // whose triangles are two or more fans joined only
                                              // at the vertex: a bow-tie (§8.3.2)
    std::vector<int> isolatedVertices;        // in no triangle
    bool manifold() const { return nonmanifoldEdges.empty() && nonmanifoldVertices.empty(); }
    bool oriented() const { return misorientedEdges.empty(); }
};

// Task 08.4 (§8.3.1-8.3.2): the mesh's faults. A fan around vertex v is a set of triangles at v
// joined one to the next across edges (v, x) that both have; v is non-manifold when its
// triangles make more than one fan. An edge used by three or more triangles is reported as
// non-manifold and not also as misoriented.
MeshReport checkMesh(const TriMesh& mesh);

// ---------------------------------------------------------------- §8.3.3: adjacency

// Task 08.5 (§8.3.3): each triangle's neighbour across each of its edges, entry k for the edge
// from corner k to corner k + 1: the one other triangle that has that edge (either way round),
// or -1 when no other triangle has it (a boundary) or more than one does (non-manifold).
std::vector<glm::ivec3> triangleNeighbours(const TriMesh& mesh);

// ---------------------------------------------------------------- §8.3.5-8.3.6: edits

// What an edit did: done, or refused with the reason and the mesh left as it was.
struct EditResult {
    bool done = false;
    std::string reason; // empty when done
};

// Task 08.6 (§8.3.5): collapses the edge (a, b): b is merged into a, which moves to `to`; the
// triangles that had both a and b are removed, the others that had b now have a, and b's
// position is removed (indices above b shift down by one). Refused, with a reason containing:
//   "not an edge"      no triangle has both a and b;
//   "link condition"   the vertices joined to both a and b are not just the third corners of
//                      the edge's triangles, or an edge of a's link is in b's link (the result
//                      would not be a manifold); the boundary counts as one more vertex,
//                      joined to every boundary vertex;
//   "fold"             a remaining triangle would turn over or become flat at `to` (its normal
//                      would not point the way it did).
// An edit leaves mesh.drawnEdges empty (every edge drawn).
EditResult collapseEdge(TriMesh& mesh, int a, int b, glm::dvec3 to);

// Task 08.7 (§8.3.6): swaps the edge (a, b) of the two triangles (a, b, c) and (b, a, d) for
// the edge (c, d): the first becomes (c, a, d) and the second (d, b, c), each in its own place
// in the list, so both keep their orientation. Refused, with a reason containing:
//   "not an interior edge"  the edge is not used by exactly two triangles, one each way;
//   "already an edge"       c and d are already joined (the swap would double that edge);
//   "fold"                  a new triangle would face away from the old pair or be flat (the
//                           quadrilateral a d b c is not convex).
EditResult swapEdge(TriMesh& mesh, int a, int b);

} // namespace mb
