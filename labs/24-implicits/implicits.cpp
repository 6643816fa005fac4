// Lab 24-implicits: your file. Book chapter 24, "Implicit Representations of Shape" (§24.2-24.9).
//
// Tasks, in order (handouts/24-implicits.md has the details and the pictures):
//   24.1 squareSegments, marchingSquares   the contour of a sampled 2D field
//   24.2 marchingCubes                     the closed mesh of a sampled 3D field
//   24.3 blobFalloff, blobbyField, smoothUnion   fields built from pieces
//   24.4 gradient, surfaceNormal           normals from the gradient
//   24.5 sphereTrace                       march along a ray in safe steps
//   24.6 refineRoot                        bisect the bracket the march found
//
// Each CG_TODO throws "not implemented" until you replace it with your code.
#include "implicits.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <string>
#include <vector>

namespace implicits {

// Task 24.1 (§24.4.1): the zero of the line from (0, a) to (1, b).
double edgeCrossing(double a, double b) {
    CG_TODO("Task 24.1: the t where the line from (0, a) to (1, b) is 0");
}

// Task 24.1 (§24.2): which crossed edges to join, inside on the left; a saddle by `centre`.
CellSegments squareSegments(const std::array<double, 4>& f, double centre) {
    CG_TODO("Task 24.1: the crossed edges to join, inside on the left; a saddle by centre");
}

// Task 24.1 (§24.2): each cell's segments, ends on the edges from their lower corners.
std::vector<Segment2> marchingSquares(const Grid2& grid) {
    CG_TODO("Task 24.1: every cell's segments, their ends on the edges");
}

// Task 24.2 (§24.6.1): faces to loops, loops to fans, one vertex per crossed grid edge.
cg::TriMesh marchingCubes(const Grid3& grid) {
    CG_TODO("Task 24.2: per cell, the faces' segments chained into loops, the loops fanned");
}

// Task 24.3 (§24.5): (1 - (r / R)^2)^3 inside the radius.
double blobFalloff(double distance, double radius) {
    CG_TODO("Task 24.3: (1 - (r / R)^2)^3 inside the radius, 0 beyond");
}

// Task 24.3 (§24.5): threshold minus the weighted falloffs.
double blobbyField(const std::vector<Blob>& blobs, double threshold, Vec3 p) {
    CG_TODO("Task 24.3: the threshold minus the weighted falloffs");
}

// Task 24.3 (§24.5): the polynomial smooth minimum.
double smoothUnion(double a, double b, double k) {
    CG_TODO("Task 24.3: min(a, b) - h^2 k / 4");
}

// Task 24.4 (§24.3): central differences along each axis.
Vec3 gradient(const Field3& f, Vec3 p, double h) {
    CG_TODO("Task 24.4: central differences along x, y and z");
}

// Task 24.4 (§24.3): the gradient made unit; none where it vanishes.
Vec3 surfaceNormal(const Field3& f, Vec3 p, double h) {
    CG_TODO("Task 24.4: the gradient, normalized");
}

// Task 24.5 (§24.9): step by d / L (at least minStep) until f < 0.
March sphereTrace(const Field3& f, const Ray& ray, const TraceOptions& options) {
    CG_TODO("Task 24.5: steps of max(f / L, minStep) until f < 0");
}

// Task 24.6 (§24.9): bisection, outside at the low end, inside at the high end.
double refineRoot(const Field3& f, const Ray& ray, double tBefore, double tAfter,
                  double tolerance) {
    CG_TODO("Task 24.6: bisect the bracket down to the tolerance");
}

} // namespace implicits
