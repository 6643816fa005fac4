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
    CG_TODO("Task 04.1: the 1/4 and 3/4 points of every edge, the wrap-around edge too");
}

// Task 04.2 (§4.2): P_0, the two points of each of the n - 1 edges, P_{n-1}.
std::vector<Point> cutCornersOpen(const std::vector<Point>& polygon) {
    CG_TODO("Task 04.2: keep the end points, cut the n - 1 edges");
}

// Task 04.3 (§4.2): check n 2^steps against kMaxPoints first (without overflowing), then repeat
// the step, each time on the last result.
std::vector<Point> cornerCut(const std::vector<Point>& polygon, bool closed, int steps) {
    CG_TODO("Task 04.3: refuse too many points, then repeat the step on the last result");
}

// Task 04.4 (§4.6): find the piece i that u falls in and its t, pick C_i, C_{i+1}, C_{i+2}
// (mod n when closed; the end points doubled when open), and weigh them by the quadratic
// B-spline basis.
Point limitCurve(const std::vector<Point>& polygon, bool closed, double u) {
    CG_TODO("Task 04.4: the uniform quadratic B-spline of the polygon at u");
}

} // namespace cornercut
