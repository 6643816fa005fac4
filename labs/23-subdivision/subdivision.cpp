// Lab 23-subdivision: your file. Book chapter 23, "Splines and Subdivision Surfaces" (§23.2-23.3).
//
// Tasks, in order (handouts/23-subdivision.md has the details and the pictures):
//   23.1 bezierPatchPoint     a bicubic Bézier patch from its 16 control points
//   23.2 buildEdges           the edge table: each edge once, its faces, sharp or smooth
//   23.3 facePoints           the centroid of each face
//   23.4 edgePoints           smooth edges: ends and face points averaged; sharp: the midpoint
//   23.5 vertexPoints         smooth, crease and corner rules, any valence
//   23.6 refine               one Catmull-Clark step, and several under a face budget
//   23.7 limitPositions       where each vertex of a quad mesh ends up after infinitely many steps
//
// Each CG_TODO throws "not implemented" until you replace it with your code.
#include "subdivision.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <utility>

namespace subdiv {

// Task 23.1 (§23.2): the tensor product: cubic Bernstein weights in u and in v, summed over the
// 4 x 4 control points.
Point bezierPatchPoint(const BezierPatch& patch, double u, double v) {
    CG_TODO("Task 23.1: the cubic Bernstein weights in u and v, times the 16 control points");
}

// Task 23.2 (§23.3): walk every face's corners, find or add the edge (a map from the sorted
// vertex pair), record the face on it, then number the edges in sorted order.
EdgeTable buildEdges(const ControlMesh& mesh) {
    CG_TODO("Task 23.2: each edge once, sorted, with its faces; refuse what is not a surface");
}

// Task 23.3 (§23.3): the sum of a face's vertices over their count.
std::vector<Point> facePoints(const ControlMesh& mesh) {
    CG_TODO("Task 23.3: the average of each face's vertices");
}

// Task 23.4 (§23.3): (V_0 + V_1 + F_0 + F_1) / 4 on a smooth edge, (V_0 + V_1) / 2 on a sharp
// one.
std::vector<Point> edgePoints(const ControlMesh& mesh, const EdgeTable& edges,
                              const std::vector<Point>& facePts) {
    CG_TODO("Task 23.4: ends and face points averaged on smooth edges, midpoints on sharp ones");
}

// Task 23.5 (§23.3): gather each vertex's edges, faces and sharp edges, then choose the rule by
// the number of sharp edges.
std::vector<Point> vertexPoints(const ControlMesh& mesh, const EdgeTable& edges,
                                const std::vector<Point>& facePts) {
    CG_TODO("Task 23.5: the smooth, crease and corner rules by the number of sharp edges");
}

// Task 23.6 (§23.3): the three kinds of new points in one array, then k quads per face and two
// creases per crease.
ControlMesh refine(const ControlMesh& mesh) {
    CG_TODO("Task 23.6: the new points, then k quads per face and two creases per crease");
}

// Task 23.6: refuse first (a negative level, or a result past the budget), then step.
ControlMesh refineUniform(const ControlMesh& mesh, int levels, std::size_t faceBudget) {
    CG_TODO("Task 23.6: refuse a negative level or too many faces, then repeat the step");
}

// Task 23.7 (§23.3): the limit masks: smooth (n^2, 4, 1) / (n (n + 5)), crease (1, 4, 1) / 6,
// corner 1.
std::vector<Point> limitPositions(const ControlMesh& mesh) {
    CG_TODO("Task 23.7: the smooth, crease and corner limit masks on a quad mesh");
}

} // namespace subdiv
