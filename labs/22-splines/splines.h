// Lab 22-splines: spline curves and subdivision curves on the 2D test bed (book chapter 22,
// §22.2-22.6).
//
// One cubic segment between two points and their tangents (Hermite), the Bézier curve of any
// degree three ways (de Casteljau, the Bernstein sum, the power form by Horner's rule), the
// Catmull-Rom spline through a polygon with uniform, centripetal and chordal parameters, the
// uniform cubic B-spline near a polygon, and the subdivision rule whose polygons converge to
// that B-spline. You write them in splines.cpp; the given driver draws them on the test bed's
// graph paper (a window with --window, picture files without).
//
// Conventions (every test depends on them):
//   - points are in mm on the paper, origin at its lower left, y up (cg/canvas.h);
//   - a piecewise curve over P_0 ... P_{n-1} has segmentCount(n, closed) cubic segments;
//     segment i is built from the four points P_i, P_{i+1}, P_{i+2}, P_{i+3} (indices mod n
//     when closed) and runs over t in [0, 1]; the whole curve's parameter u in
//     [0, segments] is segment floor(u) at t = u - floor(u) (locateSegment);
//   - an open curve needs 4 points, a closed one 3: with fewer there is no segment.
//
// This header is given: read it, don't edit it.
#pragma once
#include "cg/error.h"
#include "cg/todo.h" // CG_TODO, in the starter
#include <array>
#include <cstddef>
#include <glm/vec2.hpp>
#include <vector>

namespace splines {

using Point = glm::dvec2; // mm
using Points = std::vector<Point>;

// The most points subdivide makes: 2^20 (16 MiB of points, a thousand times what a picture
// needs). More steps are refused, not capped, so a picture never shows fewer than asked for.
constexpr std::size_t kMaxPoints = std::size_t(1) << 20;

// How many cubic segments a piecewise curve over n points has: n - 3 open (the first and last
// point only steer the ends), n closed.
inline std::size_t segmentCount(std::size_t n, bool closed) {
    if (closed) return n >= 3 ? n : 0;
    return n >= 4 ? n - 3 : 0;
}

// Task 22.1 (§22.3): the cubic Hermite segment that starts at p0 with velocity v0 and ends at
// p1 with velocity v1, at t (any t; [0, 1] is the segment):
//     H(t) = (2t^3 - 3t^2 + 1) p0 + (t^3 - 2t^2 + t) v0 + (-2t^3 + 3t^2) p1 + (t^3 - t^2) v1.
Point hermite(Point p0, Point v0, Point p1, Point v1, double t);

// Task 22.2 (§22.3.1): the Bézier curve of degree n = control.size() - 1 at t, by de
// Casteljau's algorithm: n rounds of (1 - t) a + t b between neighbours, each round one point
// shorter, until one point is left. Any t (outside [0, 1] it extrapolates). Throws
// cg::InputError when control is empty. One point: the curve is that point.
Point deCasteljau(const Points& control, double t);

// Task 22.3 (§22.3.1): the Bernstein polynomial B_{n,i}(t) = C(n, i) t^i (1 - t)^(n - i), with
// C(n, i) = n! / (i! (n - i)!) and 0^0 = 1 (so B_{n,0}(0) = B_{n,n}(1) = 1); 0 when i < 0 or
// i > n. Throws cg::InputError when n < 0.
double bernstein(int n, int i, double t);
// The same curve as Task 22.2, as the Bernstein sum: sum over i of B_{n,i}(t) P_i. Throws
// cg::InputError when control is empty.
Point bezierBernstein(const Points& control, double t);

// Task 22.4 (§22.2): the same curve in the power basis, B(t) = a_0 + a_1 t + ... + a_n t^n:
// returns a_0 ... a_n, where a_k = C(n, k) times the k-th forward difference of the control
// points, sum over j <= k of (-1)^(k - j) C(k, j) P_j. Throws cg::InputError when control is
// empty.
Points bezierToPower(const Points& control);
// The polynomial with these coefficients (a_0 first) at t, by Horner's rule:
// (...((a_n t + a_{n-1}) t + a_{n-2}) t ...) t + a_0. Throws cg::InputError when empty.
Point horner(const Points& coefficients, double t);

// Task 22.5 (§22.4): where the whole curve's parameter u falls: segment floor(u) at
// t = u - floor(u). A knot u = k is the start of segment k (t = 0), except the open curve's
// last knot u = segments, which is the end of the last segment (t = 1). A closed curve repeats
// with period `segments` in u. Throws cg::InputError when segments is 0, u is not finite, or
// (open) u is outside [0, segments].
struct SegmentParameter {
    std::size_t segment; // 0 ... segments - 1
    double t;            // in [0, 1]
};
SegmentParameter locateSegment(std::size_t segments, bool closed, double u);

// Task 22.5 (§22.4): segment i of the uniform Catmull-Rom spline: the Hermite segment (Task
// 22.1) from P_{i+1} to P_{i+2} with the tangents (P_{i+2} - P_i) / 2 and
// (P_{i+3} - P_{i+1}) / 2 (indices mod n when closed). The curve passes through every point
// but the open curve's first and last. Throws cg::InputError when i >= segmentCount(n, closed)
// or t is outside [0, 1] (a NaN included).
Point catmullRomUniform(const Points& points, bool closed, std::size_t i, double t);

// Task 22.6 (§22.4.1): segment i of the Catmull-Rom spline whose knots are spaced by the
// distances between the points raised to alpha: d_j = |P_{i+j+1} - P_{i+j}|^alpha for
// j = 0, 1, 2 (alpha = 0 uniform, 1/2 centripetal, 1 chordal). With t_0 = 0, t_1 = d_0,
// t_2 = d_0 + d_1, t_3 = d_0 + d_1 + d_2 and the points Q_0 ... Q_3 = P_i ... P_{i+3}, it is the
// Hermite segment from Q_1 to Q_2 with the tangents
//     m_1 = d_1 ((Q_1 - Q_0) / d_0 - (Q_2 - Q_0) / (d_0 + d_1) + (Q_2 - Q_1) / d_1),
//     m_2 = d_1 ((Q_2 - Q_1) / d_1 - (Q_3 - Q_1) / (d_1 + d_2) + (Q_3 - Q_2) / d_2),
// the tangents of the curve through Q_0 ... Q_3 at the knots t_0 ... t_3, scaled to the
// segment's own t in [0, 1]. Coincident points (a distance of 0, or one too small to square)
// make an interval of 0; the convention: a difference quotient over an interval of 0 is 0. So a
// segment between coincident points is that point, and a point with a coincident neighbour has a
// tangent of length 0: no NaN, ever. alpha = 0 makes every interval 1 (x^0 = 1, 0^0 too): the
// uniform spline of Task 22.5. Throws cg::InputError when alpha is outside [0, 1] (a NaN
// included), and as Task 22.5 does.
Point catmullRom(const Points& points, bool closed, double alpha, std::size_t i, double t);

// Task 22.7 (§22.5): the uniform cubic B-spline basis at t in [0, 1]:
//     b_0 = (1 - t)^3 / 6,  b_1 = (3t^3 - 6t^2 + 4) / 6,  b_2 = (-3t^3 + 3t^2 + 3t + 1) / 6,
//     b_3 = t^3 / 6,
// four weights that are never negative and sum to 1.
std::array<double, 4> bsplineBasis(double t);
// Segment i of the uniform cubic B-spline of the points: b_0 P_i + b_1 P_{i+1} + b_2 P_{i+2}
// + b_3 P_{i+3} (indices mod n when closed). It starts at (P_i + 4 P_{i+1} + P_{i+2}) / 6 and
// passes near the points, not through them. Throws cg::InputError as Task 22.5 does.
Point bspline(const Points& points, bool closed, std::size_t i, double t);

// Task 22.8 (§22.6): one step of the cubic B-spline's subdivision rule. Each edge P_j P_{j+1}
// gives its midpoint E_j = (P_j + P_{j+1}) / 2; each point with two neighbours gives
// V_j = (P_{j-1} + 6 P_j + P_{j+1}) / 8. The new polygon is E_0, V_1, E_1, V_2, ..., in order:
// closed (indices mod n), E_0, V_1, E_1, ..., V_{n-1}, E_{n-1}, V_0, 2n points; open, E_0, V_1,
// E_1, ..., V_{n-2}, E_{n-2}, 2n - 3 points. Its B-spline is the B-spline of the old points,
// with twice as many segments. A polygon with no segment (segmentCount 0) is returned unchanged.
Points subdivideStep(const Points& points, bool closed);

// Task 22.8 (§22.6): `steps` steps, each on the result of the one before; 0 steps return the
// points. Throws cg::InputError (one line, naming the count and kMaxPoints) when the points would
// pass kMaxPoints, or when steps < 0, before doing any work.
Points subdivide(const Points& points, bool closed, int steps);

} // namespace splines
