// Lab 34-npr: the declarations of the tasks (given; read it, do not edit it). Book chapter 34,
// "Expressive Rendering": lines drawn from a mesh's geometry (§34.5: contours and creases;
// §34.5.1: ridges and valleys) and drawn as strokes with a width and a taper (§34.3).
//
// The mesh is the kit's cg::TriMesh (cg/mesh.h): positions and counter-clockwise triangles.
// An edge set is a list of the mesh's edges, each with the one or two triangles beside it.
#pragma once
#include "cg/mesh.h"
#include "cg/todo.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

namespace npr {

// One edge of a mesh: its ends (v0 < v1) and the triangles that share it. face1 is -1 on a
// boundary edge (an open mesh's rim), which has one triangle only.
struct Edge {
    int v0 = 0, v1 = 0;
    int face0 = -1, face1 = -1;
};
using Edges = std::vector<Edge>;

// Where the viewer is: a perspective eye at a point, or an orthographic view along one
// direction. The view vector at a surface point p points from p towards the viewer: eye - p
// in perspective, -direction in an orthographic view (§34.5).
struct View {
    bool perspective = true;
    glm::dvec3 eye{0.0, 0.0, 5.0};        // perspective: the centre of projection
    glm::dvec3 direction{0.0, 0.0, -1.0}; // orthographic: where the view looks (need not be unit)
};

// ---- Task 34.1: the edges of a mesh and its face normals ------------------------------------

// The unit normal of triangle `face`, normalize((p1 - p0) x (p2 - p0)): the side its corners
// turn counter-clockwise around. A degenerate (zero-area) triangle has the zero vector.
glm::dvec3 faceNormal(const cg::TriMesh& mesh, int face);

// Every edge of the mesh once, sorted by (v0, v1), with the triangles beside it: face0 the
// lower triangle index, face1 the higher, or -1 when only one triangle has the edge.
// The mesh is manifold (the given reader refuses an edge with three triangles).
Edges meshEdges(const cg::TriMesh& mesh);

// ---- Task 34.2: contours --------------------------------------------------------------------

// Whether the viewer sees triangle `face` from its front: n . v > 0, with v the view vector at
// the triangle's first corner (any point of its plane gives the same sign). Exactly grazing
// (n . v = 0) is not front-facing, nor is a degenerate triangle.
bool frontFacing(const cg::TriMesh& mesh, int face, const View& view);

// The contour (§34.5): the edges between a front-facing and a back-facing triangle, and every
// boundary edge (the rim of an open surface is always drawn). In the order of `edges`.
Edges contourEdges(const cg::TriMesh& mesh, const Edges& edges, const View& view);

// ---- Task 34.3: creases ---------------------------------------------------------------------

// The angle between the normals of the edge's two triangles, in radians in [0, pi]: 0 where
// the surface is flat across the edge. A boundary edge, or one beside a degenerate triangle,
// has 0.
double dihedralAngle(const cg::TriMesh& mesh, const Edge& edge);

// The creases (§34.5): the edges whose dihedral angle is more than `thresholdRadians`.
Edges creaseEdges(const cg::TriMesh& mesh, const Edges& edges, double thresholdRadians);

// ---- Task 34.4: ridges and valleys ----------------------------------------------------------

// The dihedral angle with the sign of the surface's bend across the edge (its discrete
// curvature, §34.5.1): positive where the surface is convex there (the far corner of face1
// lies behind face0's plane), negative where it is concave, 0 on a boundary or a flat edge.
double signedDihedralAngle(const cg::TriMesh& mesh, const Edge& edge);

struct RidgesAndValleys {
    Edges ridges;  // convex edges bent more than the threshold
    Edges valleys; // concave edges bent more than the threshold
};

// Ridges (signed angle > threshold) and valleys (signed angle < -threshold), each in the order
// of `edges`.
RidgesAndValleys ridgesAndValleys(const cg::TriMesh& mesh, const Edges& edges,
                                  double thresholdRadians);

// ---- Task 34.5: strokes ---------------------------------------------------------------------

// The edges chained into polylines of vertex indices (§34.3: a line is drawn as one stroke, not
// as many dashes). A chain runs through vertices where exactly two of the edges meet and stops
// at any other vertex (an end, or a junction of three or more). Chains from such vertices come
// first, taken by vertex index and then in the order of `edges`; what is left are closed loops,
// each starting at its first edge in `edges` and ending at the vertex it started from (that
// vertex appears at both ends). Every edge is in exactly one chain.
std::vector<std::vector<int>> chainEdges(const Edges& edges);

// The stroke's width at arc length s along a stroke of `length`: `width` in the middle,
// narrowing linearly to 0 at both ends over `taper` times the length (0 <= taper <= 0.5;
// taper 0 is a stroke of even width).
double strokeWidth(double s, double length, double width, double taper);

// The outline of a stroke along `points` (mm on the canvas) as one polygon: the left side
// (points offset by half the width along the left normal at each point) from the first point
// to the last, then the right side back. The normal at an inner point is the mean of its two
// segments' normals, normalized; a closed stroke (last point equal to the first) has no ends,
// so it is not tapered and its first point's normal is the mean of the first and last
// segments'. A stroke of fewer than two distinct points has no outline (an empty list).
std::vector<glm::vec2> strokeOutline(const std::vector<glm::vec2>& points, double width,
                                     double taper);

} // namespace npr
