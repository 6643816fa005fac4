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
    const double t2 = t * t, t3 = t2 * t;
    const double h00 = 2 * t3 - 3 * t2 + 1; // p0: 1 at t = 0, 0 at t = 1, flat at both ends
    const double h10 = t3 - 2 * t2 + t;     // v0: slope 1 at t = 0, 0 at both ends
    const double h01 = -2 * t3 + 3 * t2;    // p1: 0 at t = 0, 1 at t = 1
    const double h11 = t3 - t2;             // v1: slope 1 at t = 1, 0 at both ends
    return h00 * p0 + h10 * v0 + h01 * p1 + h11 * v1;
}

// Task 22.2 (§22.3.1): copy the control points, then n rounds of (1 - t) a + t b in place.
Point deCasteljau(const Points& control, double t) {
    if (control.empty()) throw cg::InputError("deCasteljau: a Bezier curve needs a control point");
    Points b = control;
    const double s = 1 - t;
    // Round r leaves n - r points; (1 - t) a + t b is a itself at t = 0 and b at t = 1, exactly.
    for (std::size_t left = b.size() - 1; left > 0; --left)
        for (std::size_t j = 0; j < left; ++j)
            b[j] = s * b[j] + t * b[j + 1];
    return b[0];
}

// Task 22.3 (§22.3.1): C(n, i) t^i (1 - t)^(n - i); build C(n, i) as a product of ratios, not
// from factorials (21! is already too big for 64 bits).
double bernstein(int n, int i, double t) {
    if (n < 0)
        throw cg::InputError("bernstein: the degree must be 0 or more, not " + std::to_string(n));
    if (i < 0 || i > n) return 0.0;
    // C(n, i) = C(n, m), m = min(i, n - i), as C(n - m + k, k) for k = 1 ... m: each partial
    // product is a whole binomial coefficient, exact while it is below 2^53.
    const int m = std::min(i, n - i);
    double c = 1;
    for (int k = 1; k <= m; ++k)
        c = c * double(n - m + k) / double(k);
    return c * std::pow(t, i) * std::pow(1 - t, n - i); // std::pow(0, 0) is 1
}

// Task 22.3 (§22.3.1): sum B_{n,i}(t) P_i.
Point bezierBernstein(const Points& control, double t) {
    if (control.empty())
        throw cg::InputError("bezierBernstein: a Bezier curve needs a control point");
    const int n = int(control.size()) - 1;
    Point sum(0.0);
    for (int i = 0; i <= n; ++i)
        sum += bernstein(n, i, t) * control[std::size_t(i)];
    return sum;
}

// Task 22.4 (§22.2): a_k = C(n, k) times the k-th forward difference of P_0 ... P_k.
Points bezierToPower(const Points& control) {
    if (control.empty())
        throw cg::InputError("bezierToPower: a Bezier curve needs a control point");
    const std::size_t n = control.size() - 1;
    Points diff = control, a(n + 1);
    double binomial = 1; // C(n, k)
    for (std::size_t k = 0; k <= n; ++k) {
        a[k] = binomial * diff[0]; // diff[0] is the k-th forward difference of P_0
        for (std::size_t j = 0; j + k < n; ++j)
            diff[j] = diff[j + 1] - diff[j];
        binomial = binomial * double(n - k) / double(k + 1);
    }
    return a;
}

// Task 22.4 (§22.2): start from a_n; multiply by t and add the next coefficient down.
Point horner(const Points& coefficients, double t) {
    if (coefficients.empty()) throw cg::InputError("horner: a polynomial needs a coefficient");
    Point b = coefficients.back();
    for (std::size_t k = coefficients.size() - 1; k-- > 0;)
        b = b * t + coefficients[k];
    return b;
}

// Task 22.5 (§22.4): wrap u into [0, segments) when closed, check it when open, then split it
// into the segment and its t; the open curve's last knot belongs to the last segment.
SegmentParameter locateSegment(std::size_t segments, bool closed, double u) {
    if (segments == 0)
        throw cg::InputError("locateSegment: the curve has no segments (an open curve needs 4 "
                             "points, a closed one 3)");
    if (!std::isfinite(u)) throw cg::InputError("locateSegment: u must be finite");
    const double count = double(segments);
    if (!closed && (u < 0 || u > count))
        throw cg::InputError("locateSegment: u = " + std::to_string(u) +
                             " is outside [0, segments] = [0, " + std::to_string(segments) + "]");
    double w = u;
    if (closed) {
        w = std::fmod(u, count); // exact, with the sign of u
        if (w < 0) w += count;
        if (w >= count) w = 0; // a hair below 0 wrapped to the period itself
    }
    // The open curve's last knot, u = segments, is the end of the last segment.
    const std::size_t i = std::min(std::size_t(w), segments - 1);
    return {i, w - double(i)};
}

// Task 22.5 (§22.4): a Hermite segment from P_{i+1} to P_{i+2}, each tangent half the chord
// between the point's two neighbours.
Point catmullRomUniform(const Points& points, bool closed, std::size_t i, double t) {
    const std::size_t n = points.size(), segments = segmentCount(n, closed);
    if (i >= segments)
        throw cg::InputError("catmullRomUniform: segment " + std::to_string(i) +
                             " of a curve with " + std::to_string(segments) + " segments");
    if (!(t >= 0 && t <= 1))
        throw cg::InputError("catmullRomUniform: t = " + std::to_string(t) + " is outside [0, 1]");
    const Point& p0 = points[i];
    const Point& p1 = points[(i + 1) % n];
    const Point& p2 = points[(i + 2) % n];
    const Point& p3 = points[(i + 3) % n];
    // Each tangent is half the chord between the point's neighbours.
    return hermite(p1, 0.5 * (p2 - p0), p2, 0.5 * (p3 - p1), t);
}

// Task 22.6 (§22.4.1): the intervals d_j = |P_{i+j+1} - P_{i+j}|^alpha, the tangents m_1, m_2
// of splines.h (a quotient over an interval of 0 is 0), then the Hermite segment.
Point catmullRom(const Points& points, bool closed, double alpha, std::size_t i, double t) {
    const std::size_t n = points.size(), segments = segmentCount(n, closed);
    if (!(alpha >= 0 && alpha <= 1))
        throw cg::InputError("catmullRom: alpha = " + std::to_string(alpha) +
                             " is outside [0, 1] (0 uniform, 1/2 centripetal, 1 chordal)");
    if (i >= segments)
        throw cg::InputError("catmullRom: segment " + std::to_string(i) + " of a curve with " +
                             std::to_string(segments) + " segments");
    if (!(t >= 0 && t <= 1))
        throw cg::InputError("catmullRom: t = " + std::to_string(t) + " is outside [0, 1]");
    const Point& q0 = points[i];
    const Point& q1 = points[(i + 1) % n];
    const Point& q2 = points[(i + 2) % n];
    const Point& q3 = points[(i + 3) % n];
    // The knot intervals: the distances to the power alpha (std::pow(0, 0) is 1).
    const double d0 = std::pow(glm::length(q1 - q0), alpha);
    const double d1 = std::pow(glm::length(q2 - q1), alpha);
    const double d2 = std::pow(glm::length(q3 - q2), alpha);
    // A difference quotient over an interval of 0 is 0: coincident points give no NaN.
    auto quotient = [](const Point& v, double d) { return d > 0 ? v / d : Point(0.0); };
    const Point m1 =
        d1 * (quotient(q1 - q0, d0) - quotient(q2 - q0, d0 + d1) + quotient(q2 - q1, d1));
    const Point m2 =
        d1 * (quotient(q2 - q1, d1) - quotient(q3 - q1, d1 + d2) + quotient(q3 - q2, d2));
    return hermite(q1, m1, q2, m2, t);
}

// Task 22.7 (§22.5): the four cubic weights of splines.h.
std::array<double, 4> bsplineBasis(double t) {
    const double s = 1 - t, t2 = t * t, t3 = t2 * t;
    return {s * s * s / 6, (3 * t3 - 6 * t2 + 4) / 6, (-3 * t3 + 3 * t2 + 3 * t + 1) / 6, t3 / 6};
}

// Task 22.7 (§22.5): the basis weights times P_i ... P_{i+3}.
Point bspline(const Points& points, bool closed, std::size_t i, double t) {
    const std::size_t n = points.size(), segments = segmentCount(n, closed);
    if (i >= segments)
        throw cg::InputError("bspline: segment " + std::to_string(i) + " of a curve with " +
                             std::to_string(segments) + " segments");
    if (!(t >= 0 && t <= 1))
        throw cg::InputError("bspline: t = " + std::to_string(t) + " is outside [0, 1]");
    const std::array<double, 4> b = bsplineBasis(t);
    Point sum(0.0);
    for (std::size_t k = 0; k < 4; ++k)
        sum += b[k] * points[(i + k) % n];
    return sum;
}

// Task 22.8 (§22.6): E_0, V_1, E_1, V_2, ...: midpoints of the edges and (1, 6, 1) / 8 at the
// points.
Points subdivideStep(const Points& points, bool closed) {
    const std::size_t n = points.size();
    if (segmentCount(n, closed) == 0) return points;
    auto edgePoint = [&](std::size_t j) { return 0.5 * points[j] + 0.5 * points[(j + 1) % n]; };
    auto vertexPoint = [&](std::size_t j) {
        return 0.125 * points[(j + n - 1) % n] + 0.75 * points[j] + 0.125 * points[(j + 1) % n];
    };
    Points out;
    out.reserve(2 * n);
    const std::size_t edges = closed ? n : n - 1;
    for (std::size_t j = 0; j < edges; ++j) {
        out.push_back(edgePoint(j));                                      // E_j
        if (closed || j + 2 < n) out.push_back(vertexPoint((j + 1) % n)); // V_{j+1}: two neighbours
    }
    return out;
}

// Task 22.8 (§22.6): count the points first (2n closed, 2n - 3 open, a step at a time, stopping
// once past kMaxPoints), then repeat the step on the last result.
Points subdivide(const Points& points, bool closed, int steps) {
    if (steps < 0)
        throw cg::InputError("subdivide: the number of steps must be 0 or more, not " +
                             std::to_string(steps));
    const std::size_t n = points.size();
    if (segmentCount(n, closed) == 0) return points; // nothing to subdivide, however often
    // The count a step at a time, stopped once past kMaxPoints: it never overflows.
    std::size_t count = n;
    for (int s = 0; s < steps && count <= kMaxPoints; ++s)
        count = closed ? 2 * count : 2 * count - 3;
    if (count > kMaxPoints)
        throw cg::InputError(
            "subdivide: " + std::to_string(n) + " points subdivided " + std::to_string(steps) +
            " times would make more than kMaxPoints = " + std::to_string(kMaxPoints) + " points");
    Points out = points;
    for (int s = 0; s < steps; ++s)
        out = subdivideStep(out, closed);
    return out;
}

} // namespace splines
