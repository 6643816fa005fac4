// Lab 07-geometry: your file. Book chapter 7, "Essential Mathematics and the Geometry of
// 2-Space and 3-Space" (§7.6-7.10).
//
// Tasks, in order (handouts/07-geometry.md has the details, the pictures and the extremes):
//   07.1 implicitForm, intersectLines   lines in parametric and implicit form, and where they meet
//   07.2 intersectRayPlane              a ray against a plane
//   07.3 intersectRaySphere             a ray against a sphere, accurate far away, float and double
//   07.4 barycentric                    barycentric coordinates from signed areas
//   07.5 windingNumber, insidePolygon   the winding number; inside by even-odd or nonzero
//   07.6 signedArea                     the signed area of a polygon
//   07.7 newellNormal                   Newell's normal of a polygon in space
//
// Each CG_TODO throws "not implemented" until you replace it with your code.
#include "geometry.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace geometry {

// Task 07.1 (§7.6): the normal turns the direction a quarter turn counter-clockwise,
// n = (-d.y, d.x); every point X of the line has dot(n, X) == dot(n, point).
ImplicitLine2 implicitForm(const Line2& line) {
    CG_TODO("Task 07.1: the implicit form of a parametric line");
}

// Task 07.1 (§7.7): solve a.point + s d == b.point + t e for s and t (two equations, two
// unknowns). The 2D cross product d x e = d.x e.y - d.y e.x is |d||e| sin(angle): test it
// against kParallelSine before you divide by it.
LineIntersection intersectLines(const Line2& a, const Line2& b) {
    CG_TODO("Task 07.1: where two parametric lines meet");
}

// Task 07.1 (§7.7): the two equations dot(na, X) == ca and dot(nb, X) == cb, solved together
// (Cramer's rule), unless the normals are parallel.
std::optional<glm::dvec2> intersectLines(const ImplicitLine2& a, const ImplicitLine2& b) {
    CG_TODO("Task 07.1: where two implicit lines meet");
}

// Task 07.2 (§7.8.1): substitute origin + t direction for X in the plane's equation and solve
// for t. Decide what to return when the ray is parallel to the plane before dividing.
std::optional<double> intersectRayPlane(const Ray& ray, const Plane& plane) {
    CG_TODO("Task 07.2: where a ray meets a plane");
}

// Task 07.3 (§7.8.2): |origin + t direction - centre|^2 == radius^2 is a quadratic in t. The
// textbook formula for its roots loses every digit when the sphere is small and far away;
// handouts/07-geometry.md shows the formulation that does not.
template <typename T>
SphereHits<T> intersectRaySphere(const RayT<T>& ray, const SphereT<T>& sphere) {
    CG_TODO("Task 07.3: where a ray meets a sphere, accurately far away");
}
// Both precisions come from the one template above (the study compares them).
template SphereHits<float> intersectRaySphere(const RayT<float>&, const SphereT<float>&);
template SphereHits<double> intersectRaySphere(const RayT<double>&, const SphereT<double>&);

// Task 07.4 (§7.9.1): each coordinate is a ratio of signed areas: beta is the area of the
// triangle (a, p, c) over that of (a, b, c), and so on. Signed, so that outside points get a
// negative coordinate; from differences of points, so that far from the origin they stay exact.
std::optional<glm::dvec3> barycentric(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
    CG_TODO("Task 07.4: barycentric coordinates from signed areas");
}

// Task 07.5 (§7.10.1): walk the edges; each edge that crosses the horizontal ray from p to the
// right adds +1 if it goes up, -1 if it goes down. The header says exactly which edges count,
// so that points on edges get a defined answer.
int windingNumber(glm::dvec2 p, const Polygon& polygon) {
    CG_TODO("Task 07.5: the winding number of the polygon around p");
}

// Task 07.5 (§7.10.2): the two rules, from the winding number.
bool insidePolygon(glm::dvec2 p, const Polygon& polygon, FillRule rule) {
    CG_TODO("Task 07.5: inside by the even-odd or the nonzero rule");
}

// Task 07.6 (§7.10.3): add up the signed areas of the triangles (q, P_i, P_i+1) for a fixed point
// q. Any q gives the same area in exact arithmetic; in floating point, choose it well.
double signedArea(const Polygon& polygon) {
    CG_TODO("Task 07.6: the signed area of a polygon");
}

// Task 07.7 (§7.10.4): Newell's method sums, over the edges (P_i, P_i+1), the signed areas of
// the polygon's shadows on the three coordinate planes: n.x from the yz-plane, and so on.
glm::dvec3 newellNormal(const std::vector<glm::dvec3>& polygon) {
    CG_TODO("Task 07.7: Newell's normal (vector area) of a polygon in space");
}

} // namespace geometry
