// Lab 07-geometry: the essential geometry of 2-space and 3-space (book chapter 7, §7.6-7.10).
//
// Lines in two forms and where they meet, rays against planes and spheres, barycentric
// coordinates, the inside of a polygon by its winding number, and the signed area and normal of
// a polygon. Later labs stand on these: the ray caster of lab 15 meets spheres and planes, the
// rasterizer interpolates with barycentric coordinates, the mesh labs take Newell's normal.
//
// Everything is computed in double, except ray-sphere, which is written once for float and
// double so that the study (--study) can compare them on spheres far from the ray's origin.
//
// This header is given: read it, don't edit it. You write the functions in geometry.cpp.
#pragma once
#include "cg/todo.h" // CG_TODO, in the starter
#include <glm/glm.hpp>
#include <optional>
#include <vector>

namespace geometry {

// ---------------------------------------------------------------- 07.1 lines in the plane

// A parametric line (§7.6): the points point + t * direction for every real t. direction != 0.
struct Line2 {
    glm::dvec2 point{0.0};
    glm::dvec2 direction{1.0, 0.0};
};

// An implicit line (§7.6): the points X with dot(normal, X) == offset. normal != 0.
struct ImplicitLine2 {
    glm::dvec2 normal{0.0, 1.0};
    double offset = 0;
};

// Two directions d, e count as parallel when |cross(d, e)| <= kParallelSine * |d| * |e|, i.e.
// when the sine of the angle between them is below this. Far below it the computed cross product
// is no bigger than its own rounding error (about 2^-52 |d||e|), so its value means nothing.
// Above it, the lines meet, however far away: lines at an angle of 1e-12 meet 1e12 away.
constexpr double kParallelSine = 1e-14;

enum class LineRelation { Meet, Parallel, Coincident };

struct LineIntersection {
    LineRelation relation = LineRelation::Parallel;
    double s = 0;          // a.point + s * a.direction == b.point + t * b.direction
    double t = 0;          //   (s, t and point mean something only when relation == Meet)
    glm::dvec2 point{0.0}; // the point where they meet
};

// Task 07.1 (§7.6): the same line in implicit form. normal is the direction turned a quarter
// turn counter-clockwise, (-d.y, d.x), not normalized; offset = dot(normal, point). So
// dot(normal, X) - offset is positive for points X on the left of the direction.
ImplicitLine2 implicitForm(const Line2& line);

// Task 07.1 (§7.7): where two parametric lines meet. Parallel when their directions are (see
// kParallelSine); Coincident when they are parallel and b.point also lies on line a, by the same
// test applied to a.direction and b.point - a.point (or b.point == a.point).
LineIntersection intersectLines(const Line2& a, const Line2& b);

// Task 07.1 (§7.7): where two implicit lines meet, or nullopt when they are parallel or the
// same line (normals parallel by the kParallelSine test).
std::optional<glm::dvec2> intersectLines(const ImplicitLine2& a, const ImplicitLine2& b);

// ---------------------------------------------------------------- 07.2, 07.3 rays in space

template <typename T> using Vec3 = glm::vec<3, T, glm::defaultp>;

// A ray: the points origin + t * direction for t >= 0. direction != 0 and need not have unit
// length: t is measured in lengths of direction.
template <typename T> struct RayT {
    Vec3<T> origin{T(0)};
    Vec3<T> direction{T(0), T(0), T(1)};
};
using Ray = RayT<double>;

// The plane through point with the given normal: the X with dot(normal, X - point) == 0.
// normal != 0, need not have unit length, and may point to either side.
struct Plane {
    glm::dvec3 point{0.0};
    glm::dvec3 normal{0.0, 0.0, 1.0};
};

// Task 07.2 (§7.8.1): the t >= 0 at which the ray meets the plane. nullopt when it does not:
// the ray is parallel to the plane (also when it lies in it), the plane is behind the origin
// (t < 0), or the meeting point is so far away that t is not a finite double.
std::optional<double> intersectRayPlane(const Ray& ray, const Plane& plane);

template <typename T> struct SphereT {
    Vec3<T> centre{T(0)};
    T radius = T(1); // > 0
};
using Sphere = SphereT<double>;

template <typename T> struct SphereHits {
    bool hit = false; // the line meets the sphere at all (a tangent line: tNear == tFar)
    T tNear = T(0);   // where the line enters the sphere
    T tFar = T(0);    // and where it leaves: tNear <= tFar. Either may be negative (behind origin)
};

// Task 07.3 (§7.8.2): where the line of the ray meets the sphere. Written once for float and
// double. It must stay accurate when the sphere is small and far away compared with its size
// (radius 1e-3 at distance 1e3, radius 1 at 1e4): within a few units in the last place of t.
template <typename T>
SphereHits<T> intersectRaySphere(const RayT<T>& ray, const SphereT<T>& sphere);

// ---------------------------------------------------------------- 07.4 barycentric coordinates

// A triangle is degenerate when twice its area is at most kDegenerateTriangle times its longest
// edge squared: its height is then below 1e-12 of its length, and its three vertices lie on one
// line up to rounding. A degenerate triangle has no barycentric coordinates.
constexpr double kDegenerateTriangle = 1e-12;

// Task 07.4 (§7.9.1): the barycentric coordinates (alpha, beta, gamma) of p in triangle abc:
// p == alpha a + beta b + gamma c and alpha + beta + gamma == 1, whichever way abc turns. All
// three are >= 0 inside and on the triangle; one or two are negative outside. nullopt when the
// triangle is degenerate.
std::optional<glm::dvec3> barycentric(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b, glm::dvec2 c);

// ---------------------------------------------------------------- 07.5-07.7 polygons

// A closed polygon: its vertices in order, the last joined back to the first. It may cross
// itself, turn either way, repeat vertices; fewer than 3 vertices enclose nothing.
using Polygon = std::vector<glm::dvec2>;

// Task 07.5 (§7.10.1, §7.10.2): how many times the polygon winds counter-clockwise around p
// (clockwise turns count -1). Points exactly on an edge follow one documented rule, the one
// rasterizers use for pixels on shared edges: an edge counts when it crosses the horizontal
// line through p half-open (lower end.y <= p.y < upper end.y) and lies strictly to the right
// of p, with the side of p computed from the edge's lower end to its upper end. So a square
// [x0, x1] x [y0, y1] contains exactly [x0, x1) x [y0, y1), and polygons that tile a region
// (say, triangles sharing edges) contain each of its points exactly once, rounding included.
int windingNumber(glm::dvec2 p, const Polygon& polygon);

// §7.10.2: which points a nonsimple polygon encloses. EvenOdd: an odd winding number (a ray from
// p crosses the polygon an odd number of times). Nonzero: a winding number other than 0.
enum class FillRule { EvenOdd, Nonzero };

// Task 07.5 (§7.10.2): whether p is inside the polygon under the given rule.
bool insidePolygon(glm::dvec2 p, const Polygon& polygon, FillRule rule);

// Task 07.6 (§7.10.3): the signed area: positive when the polygon turns counter-clockwise. For a
// polygon that crosses itself, each region counts as many times as the polygon winds around it.
// It must keep its digits far from the origin (a unit square at (1e8, 1e8) has area 1).
double signedArea(const Polygon& polygon);

// Task 07.7 (§7.10.4): Newell's vector area of a polygon in space: perpendicular to its plane,
// pointing to the side from which the vertices turn counter-clockwise, its length the area.
// Right for concave polygons, collinear neighbours, and polygons only nearly planar.
glm::dvec3 newellNormal(const std::vector<glm::dvec3>& polygon);

} // namespace geometry
