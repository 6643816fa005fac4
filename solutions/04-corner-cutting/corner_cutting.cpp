// Lab 04-corner-cutting: your file. Book chapter 4, "A 2D Graphics Test Bed" (§4.2-4.6).
//
// Tasks, in order (handouts/04-corner-cutting.md has the details and the pictures):
//   04.1 cutCornersClosed   one corner-cutting step on a closed polygon
//   04.2 cutCornersOpen     one step on an open polygon, its end points kept
//   04.3 cornerCut          n steps, each on the last result; refuse more than kMaxPoints
//   04.4 limitCurve         the uniform quadratic B-spline the steps converge to
//
// Each CG_TODO throws "not implemented" until you replace it with your code.
#include "corner_cutting.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace cornercut {

// Task 04.1 (§4.2): each edge P_i P_{i+1}, the wrap-around edge P_{n-1} P_0 included, gives
// 3/4 P_i + 1/4 P_{i+1} and then 1/4 P_i + 3/4 P_{i+1}.
std::vector<Point> cutCornersClosed(const std::vector<Point>& polygon) {
    const std::size_t n = polygon.size();
    if (n < 2) return polygon;
    std::vector<Point> cut;
    cut.reserve(2 * n);
    for (std::size_t i = 0; i < n; ++i) {
        const Point& p = polygon[i];
        const Point& q = polygon[(i + 1) % n]; // the last edge wraps around to P_0
        cut.push_back(0.75 * p + 0.25 * q);    // a quarter of the way from P to Q
        cut.push_back(0.25 * p + 0.75 * q);    // three quarters
    }
    return cut;
}

// Task 04.2 (§4.2): P_0, the two points of each of the n - 1 edges, P_{n-1}.
std::vector<Point> cutCornersOpen(const std::vector<Point>& polygon) {
    const std::size_t n = polygon.size();
    if (n < 2) return polygon;
    std::vector<Point> cut;
    cut.reserve(2 * n);
    cut.push_back(polygon.front()); // the end points stay where they are
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const Point& p = polygon[i];
        const Point& q = polygon[i + 1];
        cut.push_back(0.75 * p + 0.25 * q);
        cut.push_back(0.25 * p + 0.75 * q);
    }
    cut.push_back(polygon.back());
    return cut;
}

// Task 04.3 (§4.2): check n 2^steps against kMaxPoints first (without overflowing), then repeat
// the step, each time on the last result.
std::vector<Point> cornerCut(const std::vector<Point>& polygon, bool closed, int steps) {
    const std::size_t n = polygon.size();
    if (steps < 0)
        throw cg::InputError("cornerCut: the number of steps must be 0 or more, not " +
                             std::to_string(steps));
    if (n < 2) return polygon; // no edge to cut: every step leaves it as it is
    // n 2^steps, doubled a step at a time and stopped once past kMaxPoints: never overflows.
    std::size_t count = n;
    for (int s = 0; s < steps && count <= kMaxPoints; ++s) count *= 2;
    if (count > kMaxPoints)
        throw cg::InputError("cornerCut: " + std::to_string(n) + " points cut " +
                             std::to_string(steps) + " times would make " + std::to_string(n) +
                             " x 2^" + std::to_string(steps) + " points, more than kMaxPoints = " +
                             std::to_string(kMaxPoints));
    std::vector<Point> cut = polygon;
    for (int s = 0; s < steps; ++s) cut = closed ? cutCornersClosed(cut) : cutCornersOpen(cut);
    return cut;
}

// Task 04.4 (§4.6): find the piece i that u falls in and its t, pick C_i, C_{i+1}, C_{i+2}
// (mod n when closed; the end points doubled when open), and weigh them by the quadratic
// B-spline basis.
Point limitCurve(const std::vector<Point>& polygon, bool closed, double u) {
    const std::size_t n = polygon.size();
    if (n == 0) throw cg::InputError("limitCurve: the polygon has no points");
    if (!std::isfinite(u)) throw cg::InputError("limitCurve: u must be finite");
    if (!closed && (u < 0 || u > double(n)))
        throw cg::InputError("limitCurve: u = " + std::to_string(u) +
                             " is outside [0, n] = [0, " + std::to_string(n) + "]");
    if (n == 1) return polygon[0];
    double w = u;
    if (closed) {
        w = u - double(n) * std::floor(u / double(n)); // into [0, n): the curve repeats
        if (w >= double(n)) w = 0;                      // u a hair below a multiple of n
    }
    const std::size_t i = std::min(std::size_t(w), n - 1); // the piece; u = n is piece n - 1's end
    const double t = w - double(i);
    // C_k: the vertices repeated around (closed), or with the end points doubled (open).
    auto c = [&](std::size_t k) -> const Point& {
        if (closed) return polygon[k % n];
        return polygon[k == 0 ? 0 : std::min(k - 1, n - 1)];
    };
    return (1 - t) * (1 - t) / 2 * c(i) + (0.5 + t - t * t) * c(i + 1) + t * t / 2 * c(i + 2);
}

} // namespace cornercut
