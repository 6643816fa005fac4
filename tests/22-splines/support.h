// Lab 22-splines: what the tests share: the references (GLM's own spline functions, and the
// tests' own evaluations from the definitions where GLM has none), point comparisons, the
// pictures, and the data files.
#pragma once
#define GLM_ENABLE_EXPERIMENTAL // glm/gtx is GLM's "experimental" shelf; spline.hpp is stable
#include "cg/points_file.h"
#include "cg/testbed.h"
#include "cg/testing.h"
#include "continuity.h"
#include "picture.h"
#include "splines.h"
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <glm/geometric.hpp>
#include <glm/gtx/spline.hpp>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <vector>

namespace sptest {

using splines::Point;
using splines::Points;

// ---- the references -----------------------------------------------------------------------

// GLM's Hermite segment: glm::hermite(v1, t1, v2, t2, s) starts at v1 with tangent t1 and ends
// at v2 with tangent t2.
inline Point glmHermite(Point p0, Point v0, Point p1, Point v1, double t) {
    return glm::hermite(p0, v0, p1, v1, t);
}

// Point j of a polygon, wrapping around.
inline const Point& at(const Points& p, std::size_t j) {
    return p[j % p.size()];
}

// Segment i of the uniform Catmull-Rom spline: GLM's glm::catmullRom(v1, v2, v3, v4, s), the
// segment from v2 to v3 with tangents (v3 - v1) / 2 and (v4 - v2) / 2.
inline Point glmCatmullRom(const Points& p, std::size_t i, double t) {
    return glm::catmullRom(at(p, i), at(p, i + 1), at(p, i + 2), at(p, i + 3), t);
}

// Segment i of the Catmull-Rom spline with knots spaced |P_{j+1} - P_j|^alpha, by Barry and
// Goldman's pyramid (1988): three rounds of interpolation between the points at the knot
// parameter s in [t_1, t_2], not the Hermite form with tangents that splines.h describes. Only
// for points with no two consecutive ones coincident (the pyramid divides by every interval).
inline Point barryGoldman(const Points& p, double alpha, std::size_t i, double t) {
    const Point q[4] = {at(p, i), at(p, i + 1), at(p, i + 2), at(p, i + 3)};
    double k[4] = {0, 0, 0, 0};
    for (int j = 1; j < 4; ++j)
        k[j] = k[j - 1] + std::pow(glm::distance(q[j - 1], q[j]), alpha);
    const double s = k[1] + t * (k[2] - k[1]);
    auto mix = [&](const Point& a, const Point& b, double ka, double kb) {
        return (kb - s) / (kb - ka) * a + (s - ka) / (kb - ka) * b;
    };
    const Point a1 = mix(q[0], q[1], k[0], k[1]);
    const Point a2 = mix(q[1], q[2], k[1], k[2]);
    const Point a3 = mix(q[2], q[3], k[2], k[3]);
    const Point b1 = mix(a1, a2, k[0], k[2]);
    const Point b2 = mix(a2, a3, k[1], k[3]);
    return mix(b1, b2, k[1], k[2]);
}

// Segment i of the uniform cubic B-spline as GLM's Hermite segment: it starts at
// (P_i + 4 P_{i+1} + P_{i+2}) / 6 with velocity (P_{i+2} - P_i) / 2 and ends at
// (P_{i+1} + 4 P_{i+2} + P_{i+3}) / 6 with velocity (P_{i+3} - P_{i+1}) / 2 (differentiate the
// basis of splines.h at 0 and 1); a cubic is fixed by its ends and their velocities.
inline Point bsplineAsHermite(const Points& p, std::size_t i, double t) {
    const Point &a = at(p, i), &b = at(p, i + 1), &c = at(p, i + 2), &d = at(p, i + 3);
    return glm::hermite((a + 4.0 * b + c) / 6.0, (c - a) / 2.0, (b + 4.0 * c + d) / 6.0,
                        (d - b) / 2.0, t);
}

// The same segment in the power basis, evaluated by GLM's glm::cubic(a3, a2, a1, a0, s)
// = ((a3 s + a2) s + a1) s + a0: the basis matrix of the uniform cubic B-spline, row by power,
//     a3 = (-P_i + 3 P_{i+1} - 3 P_{i+2} + P_{i+3}) / 6,  a2 = (P_i - 2 P_{i+1} + P_{i+2}) / 2,
//     a1 = (P_{i+2} - P_i) / 2,  a0 = (P_i + 4 P_{i+1} + P_{i+2}) / 6.
inline Point bsplineAsCubic(const Points& p, std::size_t i, double t) {
    const Point &a = at(p, i), &b = at(p, i + 1), &c = at(p, i + 2), &d = at(p, i + 3);
    return glm::cubic((-a + 3.0 * b - 3.0 * c + d) / 6.0, (a - 2.0 * b + c) / 2.0, (c - a) / 2.0,
                      (a + 4.0 * b + c) / 6.0, t);
}

// A cubic Bézier curve as GLM's Hermite segment: it leaves P_0 with velocity 3 (P_1 - P_0) and
// reaches P_3 with velocity 3 (P_3 - P_2) (§22.3.1).
inline Point bezierAsHermite(const Points& p, double t) {
    return glm::hermite(p[0], 3.0 * (p[1] - p[0]), p[3], 3.0 * (p[3] - p[2]), t);
}

// The Bézier curve by its recursive definition: the curve of P_0 ... P_n is (1 - t) times the
// curve of P_0 ... P_{n-1} plus t times that of P_1 ... P_n. 2^n calls: degree 12 at most.
inline Point bezierRecursive(const Points& p, std::size_t first, std::size_t last, double t) {
    if (first == last) return p[first];
    return (1 - t) * bezierRecursive(p, first, last - 1, t) +
           t * bezierRecursive(p, first + 1, last, t);
}
inline Point bezierRecursive(const Points& p, double t) {
    return bezierRecursive(p, 0, p.size() - 1, t);
}

// C(n, k) from Pascal's triangle, in long double (exact to n = 66).
inline long double pascal(int n, int k) {
    if (k < 0 || k > n) return 0;
    std::vector<long double> row(std::size_t(n) + 1, 0);
    row[0] = 1;
    for (int m = 1; m <= n; ++m)
        for (int j = m; j > 0; --j)
            row[std::size_t(j)] += row[std::size_t(j) - 1];
    return row[std::size_t(k)];
}

// One subdivision step, from its definition: the vertex points and the edge points in two
// lists, then interleaved edge first (closed: every point and edge; open: the inner points and
// every edge).
inline Points oracleStep(const Points& p, bool closed) {
    const std::size_t n = p.size();
    if (splines::segmentCount(n, closed) == 0) return p;
    Points edges, vertices;
    for (std::size_t j = 0; j < (closed ? n : n - 1); ++j)
        edges.push_back((p[j] + at(p, j + 1)) / 2.0);
    for (std::size_t j = 1; j < (closed ? n + 1 : n - 1); ++j)
        vertices.push_back((at(p, j - 1) + 6.0 * at(p, j) + at(p, j + 1)) / 8.0);
    Points r;
    for (std::size_t j = 0; j < edges.size(); ++j) {
        r.push_back(edges[j]);
        if (j < vertices.size()) r.push_back(vertices[j]);
    }
    return r;
}

// ---- comparisons --------------------------------------------------------------------------

inline std::string str(const Point& p) {
    std::ostringstream s;
    s.precision(12);
    s << "(" << p.x << ", " << p.y << ")";
    return s.str();
}
inline std::string str(const Points& ps) {
    std::string s;
    for (std::size_t i = 0; i < ps.size() && i < 10; ++i)
        s += (i ? " " : "") + str(ps[i]);
    return s + (ps.size() > 10 ? " ..." : "");
}
inline bool finite(const Point& p) {
    return std::isfinite(p.x) && std::isfinite(p.y);
}
inline bool finite(const Points& ps) {
    return std::all_of(ps.begin(), ps.end(), [](const Point& p) { return finite(p); });
}
inline double size(const Point& p) {
    return std::max({1.0, std::fabs(p.x), std::fabs(p.y)});
}

// |got - want| <= tol times the coordinates' size (at least 1).
inline ::testing::AssertionResult near(const Point& got, const Point& want, double tol = 1e-12) {
    if (finite(got) && glm::distance(got, want) <= tol * size(want))
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "got " << str(got) << ", want " << str(want);
}

inline void expectPoints(const Points& got, const Points& want, const std::string& hint,
                         double tol = 1e-12) {
    ASSERT_EQ(got.size(), want.size())
        << hint << "\n  got:  " << str(got) << "\n  want: " << str(want);
    for (std::size_t i = 0; i < got.size(); ++i)
        EXPECT_TRUE(near(got[i], want[i], tol)) << "point " << i << ": " << hint;
}

using cg::testing::expectRefused; // InputError with one line, or "not implemented"

// ---- curves as polylines, self-intersection -----------------------------------------------

// Every segment sampled k times, as one polyline.
template <typename SegmentFn> Points sampled(std::size_t segments, SegmentFn segment, int k = 64) {
    Points line;
    for (std::size_t i = 0; i < segments; ++i)
        for (int j = 0; j < k; ++j)
            line.push_back(segment(i, double(j) / k));
    line.push_back(segment(segments - 1, 1.0));
    return line;
}

// How many pairs of chords of the polyline cross (neighbouring chords, which share a point,
// are not counted): 0 for a curve that never crosses itself.
inline int crossings(const Points& line) {
    auto cross = [](Point a, Point b) { return a.x * b.y - a.y * b.x; };
    int count = 0;
    for (std::size_t i = 0; i + 1 < line.size(); ++i)
        for (std::size_t j = i + 2; j + 1 < line.size(); ++j) {
            const Point r = line[i + 1] - line[i], s = line[j + 1] - line[j];
            const double d = cross(r, s);
            if (d == 0) continue;
            const double u = cross(line[j] - line[i], s) / d, v = cross(line[j] - line[i], r) / d;
            if (u > 0 && u < 1 && v > 0 && v < 1) ++count;
        }
    return count;
}

// The velocity at t inside a segment by the central difference over +-2h, exact for quartics:
// (f(t - 2h) - 8 f(t - h) + 8 f(t + h) - f(t + 2h)) / (12 h), h = 1/64.
template <typename F> Point velocityAt(F f, double t) {
    const double h = 1.0 / 64;
    return (f(t - 2 * h) - 8.0 * f(t - h) + 8.0 * f(t + h) - f(t + 2 * h)) / (12 * h);
}

// ---- data and pictures --------------------------------------------------------------------

inline Points dataPoints(const std::string& name) {
    return cg::readPointsFile(std::string(CG_LAB_DATA_DIR) + "/" + name);
}

// The test bed's batch-mode picture, as the driver writes it.
inline cg::Image picture(const Points& points, splines::Curve curve, bool closed, int steps = 3) {
    cg::TestBedOptions o;
    o.widthMm = splines::kPaperWidthMm;
    o.heightMm = splines::kPaperHeightMm;
    o.pixelsPerMm = splines::kPixelsPerMm;
    return cg::testBedPicture(o, points,
                              [&](cg::Canvas& c, const Points& p) {
                                  splines::drawSplines(c, p, curve, closed, steps);
                              })
        .render(splines::kPixelsPerMm);
}

constexpr const char* kPictureHint =
    "Compare output.png with reference.png. A curve that misses the points it should pass "
    "through, or bulges where it should hug: the tangents (Tasks 22.1, 22.5, 22.6). Loops on "
    "the short edge in every colour: the knot intervals (Task 22.6). A B-spline too far from "
    "its points, or through them: the basis (Task 22.7). A subdivision polygon off the curve: "
    "the mask (1, 6, 1) / 8 and (1, 1) / 2 (Task 22.8).";

} // namespace sptest
