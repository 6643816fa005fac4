// Lab 34-npr: your file. Book chapter 34, "Expressive Rendering" (§34.3, §34.5, §34.5.1).
//
// Tasks, in order (handouts/34-npr.md has the details and the pictures):
//   34.1 faceNormal, meshEdges                  the edges of a mesh, with the faces beside each
//   34.2 frontFacing, contourEdges              contours: where front and back faces meet
//   34.3 dihedralAngle, creaseEdges             creases: edges bent more than a threshold
//   34.4 signedDihedralAngle, ridgesAndValleys  ridges (convex) and valleys (concave)
//   34.5 chainEdges, strokeWidth, strokeOutline strokes: chains, width and taper
//
// Each CG_TODO throws "not implemented" until you replace it with your code.
#include "npr.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <utility>

namespace npr {

// Task 34.1 (§34.5): (p1 - p0) x (p2 - p0), normalized; the zero vector for a zero-area triangle.
glm::dvec3 faceNormal(const cg::TriMesh& mesh, int face) {
    CG_TODO("Task 34.1: the unit normal (p1 - p0) x (p2 - p0), zero for a degenerate triangle");
}

// Task 34.1 (§34.5): each triangle's three sides as (min, max) pairs; sort them, and each run of
// equal pairs is one edge with its one or two triangles.
Edges meshEdges(const cg::TriMesh& mesh) {
    CG_TODO("Task 34.1: each edge once, sorted, with its one or two triangles");
}

// Task 34.2 (§34.5): n . v > 0, v = eye - p0 in perspective, -direction in an orthographic view.
bool frontFacing(const cg::TriMesh& mesh, int face, const View& view) {
    CG_TODO("Task 34.2: n . v > 0 with the view vector at the first corner");
}

// Task 34.2 (§34.5): a boundary edge, or one whose two triangles differ in frontFacing.
Edges contourEdges(const cg::TriMesh& mesh, const Edges& edges, const View& view) {
    CG_TODO("Task 34.2: boundary edges and edges between front and back faces");
}

// Task 34.3 (§34.5): atan2(|n0 x n1|, n0 . n1), which keeps its digits near 0 and near pi
// (acos of the dot product loses them there).
double dihedralAngle(const cg::TriMesh& mesh, const Edge& edge) {
    CG_TODO("Task 34.3: the angle between the two face normals");
}

// Task 34.3 (§34.5): the edges with dihedralAngle > the threshold (radians).
Edges creaseEdges(const cg::TriMesh& mesh, const Edges& edges, double thresholdRadians) {
    CG_TODO("Task 34.3: the edges bent more than the threshold");
}

// Task 34.4 (§34.5.1): face1's corner off the edge is behind face0's plane where the surface is
// convex (n0 . (q - p) < 0), in front where it is concave.
double signedDihedralAngle(const cg::TriMesh& mesh, const Edge& edge) {
    CG_TODO("Task 34.4: the dihedral angle, positive where convex");
}

// Task 34.4 (§34.5.1): ridges above the threshold, valleys below minus the threshold.
RidgesAndValleys ridgesAndValleys(const cg::TriMesh& mesh, const Edges& edges,
                                  double thresholdRadians) {
    CG_TODO("Task 34.4: convex and concave edges past the threshold");
}

// Task 34.5 (§34.3): walk from each vertex where the number of edges is not 2, along each of
// its edges not yet taken, until another such vertex; then the loops that are left.
std::vector<std::vector<int>> chainEdges(const Edges& edges) {
    CG_TODO("Task 34.5: the edges chained into polylines");
}

// Task 34.5 (§34.3): width times min(1, s / (taper L), (L - s) / (taper L)).
double strokeWidth(double s, double length, double width, double taper) {
    CG_TODO("Task 34.5: the width along the stroke, tapered at both ends");
}

// Task 34.5 (§34.3): consecutive repeats dropped; each point offset by half its width along its
// normal, left side forwards, right side backwards.
std::vector<glm::vec2> strokeOutline(const std::vector<glm::vec2>& points, double width,
                                     double taper) {
    CG_TODO("Task 34.5: the stroke as one polygon, left side then right side back");
}

} // namespace npr
