// Lab 22-splines: your file. Book chapter 22, "Splines and Subdivision Curves" (§22.2-22.6).
//
// Tasks, in order (handouts/22-splines.md has the details and the pictures):
//   22.1 hermite              one cubic segment from two points and two tangents
//   22.2 deCasteljau          a Bézier curve of any degree by repeated interpolation
//   22.3 bernstein            the Bernstein basis, and the Bézier curve as its sum
//   22.4 bezierToPower        the same curve in the power basis, evaluated by Horner's rule
//   22.5 catmullRomUniform    locate a segment; the uniform Catmull-Rom spline through points
//   22.6 catmullRom           Catmull-Rom with knots from the distances: centripetal, chordal
//   22.7 bspline              the uniform cubic B-spline basis and curve
//   22.8 subdivide            the subdivision rule that converges to the cubic B-spline
//
// Each CG_TODO throws "not implemented" until you replace it with your code.
#include "splines.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <string>

namespace splines {

// Task 22.1 (§22.3): the four Hermite basis polynomials weigh p0, v0, p1, v1.
Point hermite(Point p0, Point v0, Point p1, Point v1, double t) {
    CG_TODO("Task 22.1: weigh p0, v0, p1, v1 by the Hermite basis at t");
}

// Task 22.2 (§22.3.1): copy the control points, then n rounds of (1 - t) a + t b in place.
Point deCasteljau(const Points& control, double t) {
    CG_TODO("Task 22.2: repeated interpolation between neighbours until one point is left");
}

// Task 22.3 (§22.3.1): C(n, i) t^i (1 - t)^(n - i); build C(n, i) as a product of ratios, not
// from factorials (21! is already too big for 64 bits).
double bernstein(int n, int i, double t) {
    CG_TODO("Task 22.3: the binomial coefficient times t^i (1 - t)^(n - i)");
}

// Task 22.3 (§22.3.1): sum B_{n,i}(t) P_i.
Point bezierBernstein(const Points& control, double t) {
    CG_TODO("Task 22.3: the Bernstein sum of the control points");
}

// Task 22.4 (§22.2): a_k = C(n, k) times the k-th forward difference of P_0 ... P_k.
Points bezierToPower(const Points& control) {
    CG_TODO("Task 22.4: the power-basis coefficients a_0 ... a_n");
}

// Task 22.4 (§22.2): start from a_n; multiply by t and add the next coefficient down.
Point horner(const Points& coefficients, double t) {
    CG_TODO("Task 22.4: Horner's rule, a_n first");
}

// Task 22.5 (§22.4): wrap u into [0, segments) when closed, check it when open, then split it
// into the segment and its t; the open curve's last knot belongs to the last segment.
SegmentParameter locateSegment(std::size_t segments, bool closed, double u) {
    CG_TODO("Task 22.5: the segment floor(u) and t = u - floor(u)");
}

// Task 22.5 (§22.4): a Hermite segment from P_{i+1} to P_{i+2}, each tangent half the chord
// between the point's two neighbours.
Point catmullRomUniform(const Points& points, bool closed, std::size_t i, double t) {
    CG_TODO("Task 22.5: the Hermite segment with the tangents (P_{i+2} - P_i) / 2, ...");
}

// Task 22.6 (§22.4.1): the intervals d_j = |P_{i+j+1} - P_{i+j}|^alpha, the tangents m_1, m_2
// of splines.h (a quotient over an interval of 0 is 0), then the Hermite segment.
Point catmullRom(const Points& points, bool closed, double alpha, std::size_t i, double t) {
    CG_TODO("Task 22.6: knots from the distances to the power alpha, then the tangents");
}

// Task 22.7 (§22.5): the four cubic weights of splines.h.
std::array<double, 4> bsplineBasis(double t) {
    CG_TODO("Task 22.7: the uniform cubic B-spline basis at t");
}

// Task 22.7 (§22.5): the basis weights times P_i ... P_{i+3}.
Point bspline(const Points& points, bool closed, std::size_t i, double t) {
    CG_TODO("Task 22.7: the weighted sum of the segment's four points");
}

// Task 22.8 (§22.6): E_0, V_1, E_1, V_2, ...: midpoints of the edges and (1, 6, 1) / 8 at the
// points.
Points subdivideStep(const Points& points, bool closed) {
    CG_TODO("Task 22.8: one step: edge midpoints and the new vertex points, in order");
}

// Task 22.8 (§22.6): count the points first (2n closed, 2n - 3 open, a step at a time, stopping
// once past kMaxPoints), then repeat the step on the last result.
Points subdivide(const Points& points, bool closed, int steps) {
    CG_TODO("Task 22.8: refuse too many points, then repeat the step on the last result");
}

} // namespace splines
