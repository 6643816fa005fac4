// Lab 23-subdivision: bicubic Bézier patches and Catmull-Clark subdivision surfaces (book
// chapter 23, §23.2-23.3).
//
// A Bézier patch evaluated from its 16 control points, then the Catmull-Clark step on a
// polygon mesh of any faces (triangles, quads, n-gons): the edge table, face points, edge
// points, vertex points (extraordinary vertices, boundaries and sharp creases included), the
// refined quad mesh, and the limit position of every vertex. You write them in
// subdivision.cpp; the given driver reads a control mesh (mesh_file.h), refines it with your
// functions and draws it through cg/mesh.h.
//
// The rules are those OpenSubdiv uses for its Catmull-Clark scheme with boundary edges and
// corners sharp ("edge and corner" boundary interpolation) and creases infinitely sharp; the
// tests hold your results against OpenSubdiv's on the same meshes.
//
// This header is given: read it, don't edit it.
#pragma once
#include "cg/error.h"
#include "cg/todo.h" // CG_TODO, in the starter
#include <array>
#include <cstddef>
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

namespace subdiv {

using Point = glm::dvec3;

// A polygon mesh: every face lists 3 or more vertex indices, counter-clockwise seen from
// outside. Creases are infinitely sharp edges, each a pair of vertex indices (either order) that
// must be an edge of the mesh. Boundary edges (in one face) are sharp without being listed.
struct ControlMesh {
    std::vector<Point> positions;
    std::vector<std::vector<int>> faces;
    std::vector<std::array<int, 2>> creases;
};

// The most faces a refinement may make: 2^20, a hundred times what a picture needs. More
// levels are refused, not capped, so a picture never shows less than asked for.
constexpr std::size_t kMaxFaces = std::size_t(1) << 20;

// ---------------------------------------------------------------- Bézier patches (§23.2)

// A bicubic Bézier patch: control point P_ij (i, j in 0 ... 3) is control[4 * i + j]; i goes
// with u, j with v. P(u, v) = sum over i, j of B_i(u) B_j(v) P_ij with the cubic Bernstein
// polynomials B_0 = (1 - t)^3, B_1 = 3t (1 - t)^2, B_2 = 3t^2 (1 - t), B_3 = t^3.
struct BezierPatch {
    std::array<Point, 16> control;
};

// Task 23.1 (§23.2): the patch's point at (u, v) in [0, 1]^2. Throws cg::InputError when u or
// v is outside [0, 1] (a NaN included).
Point bezierPatchPoint(const BezierPatch& patch, double u, double v);

// ---------------------------------------------------------------- Catmull-Clark (§23.3)

// One edge of the mesh: its ends, v[0] < v[1]; the first face (in face order) that has it and
// the second, -1 on a boundary; sharp: a boundary edge or a crease.
struct Edge {
    std::array<int, 2> v;
    std::array<int, 2> faces;
    bool sharp;
};

// Every edge of the mesh once, sorted by (v[0], v[1]), and for face f and corner i the index of
// the edge from faces[f][i] to faces[f][(i + 1) % k] in faceEdges[f][i].
struct EdgeTable {
    std::vector<Edge> edges;
    std::vector<std::vector<int>> faceEdges;
};

// Task 23.2 (§23.3): the edge table. Throws cg::InputError (one line, naming the edge's two
// vertices) when an edge is in more than two faces or twice in one direction (faces that
// disagree about which way is out), or when a crease is not an edge of the mesh; and (naming the
// face) when a face has fewer than 3 vertices or names a vertex that does not exist.
EdgeTable buildEdges(const ControlMesh& mesh);

// Task 23.3 (§23.3): one face point per face, the average (centroid) of its vertices.
std::vector<Point> facePoints(const ControlMesh& mesh);

// Task 23.4 (§23.3): one point per edge of the table, in its order. A smooth edge (two faces,
// no crease): the average of its two ends and the face points of its two faces. A sharp edge
// (boundary or crease): the midpoint of its ends.
std::vector<Point> edgePoints(const ControlMesh& mesh, const EdgeTable& edges,
                              const std::vector<Point>& facePts);

// Task 23.5 (§23.3): one point per vertex, where vertex V moves, by the number of sharp edges
// at it:
//   0 or 1 (smooth; one is a "dart"): (Q + 2R + (n - 3) V) / n, with n the vertex's valence
//     (its number of edges), Q the average of the face points of the faces around it and R the
//     average of the midpoints of its edges;
//   2 (crease or boundary): (A + 6V + B) / 8, with A and B the far ends of its two sharp edges;
//   3 or more, or a boundary vertex in one face only (a corner): V itself.
// A vertex in no face stays where it is.
std::vector<Point> vertexPoints(const ControlMesh& mesh, const EdgeTable& edges,
                                const std::vector<Point>& facePts);

// Task 23.6 (§23.3): one Catmull-Clark step. The new positions are the face points (face
// order), then the edge points (edge table order), then the vertex points (vertex order). A
// face with k corners becomes k quads, corner i's quad being
//     (vertex point of corner i, edge point of edge i, the face point, edge point of edge i - 1)
// with edge i from corner i to corner i + 1 (mod k); faces keep their order, each face's quads
// in corner order. Each crease (a, b) becomes two creases, (vertex point of a, its edge point)
// and (its edge point, vertex point of b), in the order of mesh.creases.
ControlMesh refine(const ControlMesh& mesh);

// How many faces `levels` steps make: the sum of the faces' corner counts after one step (a face
// with k corners makes k quads), four times as many at each step after that; the mesh's own
// face count for 0 levels. Saturates at SIZE_MAX rather than wrapping.
inline std::size_t refinedFaceCount(const ControlMesh& mesh, int levels) {
    if (levels <= 0) return mesh.faces.size();
    std::size_t faces = 0;
    for (const auto& face : mesh.faces)
        faces += face.size();
    for (int level = 1; level < levels; ++level)
        faces = faces > SIZE_MAX / 4 ? SIZE_MAX : faces * 4;
    return faces;
}

// Task 23.6: `levels` steps, each on the result of the one before; 0 levels return the mesh.
// Throws cg::InputError (one line, naming the level, the face count and the budget) when the
// result would have more than faceBudget faces (refinedFaceCount), or when levels < 0, before
// doing any work.
ControlMesh refineUniform(const ControlMesh& mesh, int levels, std::size_t faceBudget = kMaxFaces);

// Task 23.7 (§23.3): where each vertex ends up after infinitely many steps, on a mesh whose
// faces are all quads (one step makes any mesh so). By the same count of sharp edges:
//   smooth: (n^2 V + 4 sum of the n neighbours + sum of the n vertices opposite V in its quads)
//     / (n (n + 5));
//   crease or boundary: (A + 4V + B) / 6;
//   corner: V.
// Throws cg::InputError when a face is not a quad.
std::vector<Point> limitPositions(const ControlMesh& mesh);

} // namespace subdiv
