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
    const glm::dvec2 n(-line.direction.y, line.direction.x); // perpendicular, to the left of d
    return {n, glm::dot(n, line.point)};
}

// Task 07.1 (§7.7): solve a.point + s d == b.point + t e for s and t (two equations, two
// unknowns). The 2D cross product d x e = d.x e.y - d.y e.x is |d||e| sin(angle): test it
// against kParallelSine before you divide by it.
LineIntersection intersectLines(const Line2& a, const Line2& b) {
    auto cross = [](glm::dvec2 u, glm::dvec2 v) { return u.x * v.y - u.y * v.x; };
    const glm::dvec2 d = a.direction, e = b.direction, w = b.point - a.point;
    const double den = cross(d, e); // |d||e| sin(angle from d to e)
    LineIntersection r;
    if (std::abs(den) <= kParallelSine * glm::length(d) * glm::length(e)) {
        // Parallel: the same line exactly when b.point is on line a, by the same test.
        const bool same = std::abs(cross(d, w)) <= kParallelSine * glm::length(d) * glm::length(w);
        r.relation = same ? LineRelation::Coincident : LineRelation::Parallel;
        return r;
    }
    // s d - t e = w; crossing both sides with e removes t, crossing with d removes s.
    r.relation = LineRelation::Meet;
    r.s = cross(w, e) / den;
    r.t = cross(w, d) / den;
    r.point = a.point + r.s * d;
    return r;
}

// Task 07.1 (§7.7): the two equations dot(na, X) == ca and dot(nb, X) == cb, solved together
// (Cramer's rule), unless the normals are parallel.
std::optional<glm::dvec2> intersectLines(const ImplicitLine2& a, const ImplicitLine2& b) {
    const glm::dvec2 na = a.normal, nb = b.normal;
    const double det = na.x * nb.y - na.y * nb.x; // |na||nb| sin(angle between the normals)
    if (std::abs(det) <= kParallelSine * glm::length(na) * glm::length(nb)) return std::nullopt;
    return glm::dvec2((a.offset * nb.y - na.y * b.offset) / det,
                      (na.x * b.offset - a.offset * nb.x) / det);
}

// Task 07.2 (§7.8.1): substitute origin + t direction for X in the plane's equation and solve
// for t. Decide what to return when the ray is parallel to the plane before dividing.
std::optional<double> intersectRayPlane(const Ray& ray, const Plane& plane) {
    // dot(n, P + t d - Q) == 0  gives  t dot(n, d) == dot(n, Q - P).
    const double nd = glm::dot(plane.normal, ray.direction);
    if (nd == 0) return std::nullopt; // parallel: it lies in the plane or never meets it
    const double t = glm::dot(plane.normal, plane.point - ray.origin) / nd;
    if (!(t >= 0) || !std::isfinite(t)) return std::nullopt; // behind the origin, or too far
    return t;
}

// Task 07.3 (§7.8.2): |origin + t direction - centre|^2 == radius^2 is a quadratic in t. The
// textbook formula for its roots loses every digit when the sphere is small and far away;
// handouts/07-geometry.md shows the formulation that does not.
template <typename T>
SphereHits<T> intersectRaySphere(const RayT<T>& ray, const SphereT<T>& sphere) {
    // a t^2 + 2 b t + c = 0 with a = d.d, b = d.l, c = l.l - r^2, l = origin - centre.
    const Vec3<T> d = ray.direction, l = ray.origin - sphere.centre;
    const T r = sphere.radius;
    const T a = glm::dot(d, d), b = glm::dot(d, l), c = glm::dot(l, l) - r * r;
    // The discriminant b^2 - a c equals a (r^2 - |f|^2), f the offset from the centre to the
    // line's nearest point. b^2 and a c are both about |d|^2 |l|^2 and cancel when the sphere
    // is far; f is computed directly and loses only half as many digits.
    const Vec3<T> f = l - (b / a) * d;
    const T disc = a * (r * r - glm::dot(f, f));
    if (disc < 0) return {};
    // The root that adds two numbers of the same sign is accurate: q = -(b + sign(b) sqrt(disc)).
    // The other root follows from the product of the roots, c / a, without a subtraction.
    const T q = -(b + std::copysign(std::sqrt(disc), b));
    if (q == 0) return {true, T(0), T(0)}; // b == 0 and disc == 0: the origin is the tangent point
    T tNear = c / q, tFar = q / a;
    if (tNear > tFar) std::swap(tNear, tFar);
    return {true, tNear, tFar};
}
// Both precisions come from the one template above (the study compares them).
template SphereHits<float> intersectRaySphere(const RayT<float>&, const SphereT<float>&);
template SphereHits<double> intersectRaySphere(const RayT<double>&, const SphereT<double>&);

// Task 07.4 (§7.9.1): each coordinate is a ratio of signed areas: beta is the area of the
// triangle (a, p, c) over that of (a, b, c), and so on. Signed, so that outside points get a
// negative coordinate; from differences of points, so that far from the origin they stay exact.
std::optional<glm::dvec3> barycentric(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
    auto cross = [](glm::dvec2 u, glm::dvec2 v) { return u.x * v.y - u.y * v.x; };
    const double area = cross(b - a, c - a); // twice the signed area of abc
    const double longest =
        std::max({glm::dot(b - a, b - a), glm::dot(c - b, c - b), glm::dot(a - c, a - c)});
    if (std::abs(area) <= kDegenerateTriangle * longest) return std::nullopt; // no coordinates
    return glm::dvec3(cross(b - p, c - p) / area,  // alpha: area of (p, b, c)
                      cross(p - a, c - a) / area,  // beta:  area of (a, p, c)
                      cross(b - a, p - a) / area); // gamma: area of (a, b, p)
}

// Task 07.5 (§7.10.1): walk the edges; each edge that crosses the horizontal ray from p to the
// right adds +1 if it goes up, -1 if it goes down. The header says exactly which edges count,
// so that points on edges get a defined answer.
int windingNumber(glm::dvec2 p, const Polygon& polygon) {
    int winding = 0;
    const size_t n = polygon.size();
    for (size_t i = 0; i < n; ++i) {
        const glm::dvec2 u = polygon[i], v = polygon[(i + 1) % n];
        const bool up = u.y < v.y;
        const glm::dvec2 lo = up ? u : v, hi = up ? v : u;
        if (!(lo.y <= p.y && p.y < hi.y)) continue; // misses the line through p (half-open)
        // p's side of the edge, always from its lower end: the same number in both polygons
        // that share the edge. Positive: p is on the left, so the edge is to p's right.
        const double side = (hi.x - lo.x) * (p.y - lo.y) - (p.x - lo.x) * (hi.y - lo.y);
        if (side > 0) winding += up ? 1 : -1;
    }
    return winding;
}

// Task 07.5 (§7.10.2): the two rules, from the winding number.
bool insidePolygon(glm::dvec2 p, const Polygon& polygon, FillRule rule) {
    const int w = windingNumber(p, polygon);
    return rule == FillRule::EvenOdd ? w % 2 != 0 : w != 0;
}

// Task 07.6 (§7.10.3): add up the signed areas of the triangles (q, P_i, P_i+1) for a fixed point
// q. Any q gives the same area in exact arithmetic; in floating point, choose it well.
double signedArea(const Polygon& polygon) {
    if (polygon.size() < 3) return 0;
    const glm::dvec2 q = polygon[0]; // near the polygon: the products stay the polygon's size
    double twice = 0;
    for (size_t i = 1; i + 1 < polygon.size(); ++i) {
        const glm::dvec2 u = polygon[i] - q, v = polygon[i + 1] - q;
        twice += u.x * v.y - u.y * v.x;
    }
    return 0.5 * twice;
}

// Task 07.7 (§7.10.4): Newell's method sums, over the edges (P_i, P_i+1), the signed areas of
// the polygon's shadows on the three coordinate planes: n.x from the yz-plane, and so on.
glm::dvec3 newellNormal(const std::vector<glm::dvec3>& polygon) {
    glm::dvec3 twice(0.0);
    if (polygon.empty()) return twice;
    const glm::dvec3 q = polygon[0]; // translation leaves the sums unchanged; keep them small
    for (size_t i = 0; i < polygon.size(); ++i) {
        const glm::dvec3 u = polygon[i] - q, v = polygon[(i + 1) % polygon.size()] - q;
        twice.x += (u.y - v.y) * (u.z + v.z);
        twice.y += (u.z - v.z) * (u.x + v.x);
        twice.z += (u.x - v.x) * (u.y + v.y);
    }
    return 0.5 * twice;
}

} // namespace geometry
