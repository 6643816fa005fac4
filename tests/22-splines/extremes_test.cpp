// Lab 22-splines: extremes (handouts/README.md: repeated control points, collinear points, 10^5
// segments, parameters exactly at knots, very high degree) and bad input. Each test names the
// failure it guards against.
#include "support.h"
#include <climits>
#include <limits>

using namespace splines;
using namespace sptest;

namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

// 100 003 points along a wave, 1/100 mm apart in x: an open curve of 100 000 segments.
Points longWave(std::size_t n) {
    Points p;
    p.reserve(n);
    for (std::size_t j = 0; j < n; ++j)
        p.push_back({0.01 * double(j), 60 + 40 * std::sin(0.001 * double(j))});
    return p;
}
} // namespace

// ---------------------------------------------------------------- Task 22.1

// Guards against: normalizing a tangent (dividing by its length, 0 here). Zero tangents are a
// legal segment: the smoothstep from p0 to p1, 3t^2 - 2t^3 of the way along.
TEST(Extremes, Task1_ZeroTangents) {
    const Point a(10, 20), b(50, 40), zero(0, 0);
    for (double t : {0.0, 0.25, 0.5, 1.0})
        EXPECT_TRUE(near(hermite(a, zero, b, zero, t), a + (3 * t * t - 2 * t * t * t) * (b - a)))
            << "t = " << t;
    EXPECT_TRUE(near(hermite(a, zero, a, zero, 0.3), a, 1e-15)) << "a segment that stays put";
}

// ---------------------------------------------------------------- Task 22.2

// Guards against: a + t (b - a) for the interpolation, which at t = 1 gives a + (b - a), a
// rounding away from b: the curve must end exactly at its last control point (a parameter
// exactly at the end of the curve), and start exactly at its first.
TEST(Extremes, Task2_EndsExactlyAtItsEndPoints) {
    const Points p = {{0.1, 0.7},    {33.3, 91.1}, {71.7, -3.9},        {110.3, 88.8},
                      {150.9, 10.1}, {0.3, 0.9},   {123.4567, 76.54321}};
    EXPECT_EQ(deCasteljau(p, 0), p.front()) << "B(0) must be P_0 exactly";
    EXPECT_EQ(deCasteljau(p, 1), p.back())
        << "B(1) must be P_n exactly: interpolate as (1 - t) a + t b, not a + t (b - a)";
}

// Guards against: a control polygon far from the origin losing the curve to cancellation: all
// points near (1e8, 1e8) mm, the curve a few mm across. (1 - t) a + t b of nearby points keeps
// their digits.
TEST(Extremes, Task2_FarFromTheOrigin) {
    const Point o(1e8, 1e8);
    const Points local = {{0, 0}, {1, 3}, {4, 4}, {6, 0}};
    Points far;
    for (const Point& q : local)
        far.push_back(o + q);
    for (double t : {0.25, 0.5, 0.75})
        EXPECT_LE(glm::distance(deCasteljau(far, t) - o, bezierAsHermite(local, t)), 1e-7)
            << "t = " << t;
}

// ---------------------------------------------------------------- Task 22.3

// Guards against: exp(i log t) for t^i, which is NaN at t = 0 (0 x -infinity), and pow with 0^0
// treated as 0: B_{n,0}(0) = B_{n,n}(1) = 1, so the Bernstein curve ends at its end points too.
TEST(Extremes, Task3_EndsExactlyAtItsEndPoints) {
    for (int n : {0, 1, 4, 9}) {
        EXPECT_EQ(bernstein(n, 0, 0.0), 1.0) << "B_{" << n << ",0}(0) = 1 (0^0 = 1)";
        EXPECT_EQ(bernstein(n, n, 1.0), 1.0) << "B_{" << n << "," << n << "}(1) = 1";
    }
    const Points p = {{0.1, 0.7}, {33.3, 91.1}, {71.7, -3.9}, {110.3, 88.8}, {150.9, 10.1}};
    EXPECT_EQ(bezierBernstein(p, 0), p.front()) << "B(0) must be P_0, no NaN";
    EXPECT_EQ(bezierBernstein(p, 1), p.back()) << "B(1) must be P_n, no NaN";
}

// Guards against: C(n, i) from factorials, which overflow 64 bits from 21! on and double from
// 171! on. C(60, 30) = 118264581564861424 (about 1.18e17): B_{60,30}(1/2) = C(60, 30) / 2^60.
TEST(Extremes, Task3_HighDegree) {
    EXPECT_NEAR(bernstein(60, 30, 0.5), 118264581564861424.0 / std::ldexp(1.0, 60), 1e-15)
        << "C(60, 30) / 2^60: build C(n, i) as a product of ratios, not from factorials";
    for (int n : {30, 60, 100}) {
        double sum = 0;
        for (int i = 0; i <= n; ++i) {
            const double b = bernstein(n, i, 0.3);
            EXPECT_TRUE(std::isfinite(b)) << "B_{" << n << "," << i << "}(0.3)";
            sum += b;
        }
        EXPECT_NEAR(sum, 1.0, 1e-13) << "degree " << n;
    }
}

// ---------------------------------------------------------------- Task 22.4

// Guards against: an off-by-one at the lowest degrees: one control point is a constant
// polynomial (a_0 = P_0), two are a line (a_0 = P_0, a_1 = P_1 - P_0).
TEST(Extremes, Task4_DegreeZeroAndOne) {
    expectPoints(bezierToPower({{3, 4}}), {{3, 4}}, "degree 0: a_0 = P_0", 0);
    expectPoints(bezierToPower({{3, 4}, {7, 1}}), {{3, 4}, {4, -3}}, "degree 1", 0);
    EXPECT_EQ(horner({{3, 4}, {4, -3}}, 1.0), Point(7, 1));
}

// ---------------------------------------------------------------- Task 22.5

// Guards against: a knot (u a whole number) landing in the wrong segment or past the last one:
// u = k is the start of segment k, except the open curve's end u = segments (the end of the last
// segment: floor(u) alone would be segment 4 of 4); a closed curve's u = segments is u = 0.
TEST(Extremes, Task5_ParametersExactlyAtKnots) {
    for (int k = 0; k < 4; ++k) {
        const SegmentParameter s = locateSegment(4, false, k);
        EXPECT_EQ(s.segment, std::size_t(k)) << "u = " << k;
        EXPECT_EQ(s.t, 0.0) << "u = " << k;
    }
    const SegmentParameter end = locateSegment(4, false, 4.0);
    EXPECT_EQ(end.segment, 3u) << "u = segments: the open curve's last knot is the end of the last "
                                  "segment (segment 3 at t = 1), not a segment 4 of 4";
    EXPECT_EQ(end.t, 1.0) << "u = segments is t = 1 of the last segment";
    const SegmentParameter below = locateSegment(4, false, std::nextafter(3.0, 0.0));
    EXPECT_EQ(below.segment, 2u) << "a hair below a knot is the end of the segment before";
    EXPECT_LT(below.t, 1.0);
    for (double u : {5.0, 10.0, -5.0, -0.0, 5e15}) {
        const SegmentParameter s = locateSegment(5, true, u);
        EXPECT_EQ(s.segment, 0u) << "closed, period 5: u = " << u << " is u = 0";
        EXPECT_EQ(s.t, 0.0) << "closed, u = " << u;
    }
    for (double u : {-1e-300, std::nextafter(5.0, 0.0), std::nextafter(-5.0, 0.0)}) {
        const SegmentParameter s = locateSegment(5, true, u);
        EXPECT_LT(s.segment, 5u) << "closed, u = " << u << ": no segment past the last";
        EXPECT_TRUE(s.t >= 0 && s.t <= 1) << "closed, u = " << u << ": t = " << s.t;
    }
}

// Guards against: work per evaluation that grows with the number of points (knots summed from
// the start), an index kept in an int or a float: 100 000 segments, each evaluated, and the far
// end located exactly.
TEST(Extremes, Task5_HundredThousandSegments) {
    const Points p = longWave(100003);
    const std::size_t s = segmentCount(p.size(), false);
    ASSERT_EQ(s, 100000u);
    const SegmentParameter far = locateSegment(s, false, 99999.75);
    EXPECT_EQ(far.segment, 99999u);
    EXPECT_EQ(far.t, 0.75);
    double worst = 0;
    for (std::size_t i = 0; i < s; ++i) {
        const Point got = catmullRomUniform(p, false, i, 0.5);
        ASSERT_TRUE(finite(got)) << "segment " << i;
        if (i % 997 == 0) worst = std::max(worst, glm::distance(got, glmCatmullRom(p, i, 0.5)));
    }
    EXPECT_LE(worst, 1e-12);
    const Points ring = longWave(100000);
    const SegmentParameter wrapped = locateSegment(segmentCount(ring.size(), true), true, 100000.5);
    EXPECT_EQ(wrapped.segment, 0u) << "closed, 100 000 segments: u = 100 000.5 is u = 0.5";
    EXPECT_EQ(wrapped.t, 0.5);
}

// Guards against: a tangent normalized (0 / 0) or a division by an edge's length where points
// repeat. The uniform spline passes through repeated points like any others.
TEST(Extremes, Task5_RepeatedPointsGiveNoNaN) {
    const Points p = {{10, 10}, {10, 10}, {40, 60}, {40, 60}, {40, 60}, {80, 20}, {80, 20}};
    for (std::size_t i = 0; i < segmentCount(p.size(), false); ++i)
        for (double t : {0.0, 0.3, 0.5, 1.0}) {
            const Point q = catmullRomUniform(p, false, i, t);
            EXPECT_TRUE(finite(q)) << "segment " << i << ", t = " << t;
            EXPECT_TRUE(near(glmCatmullRom(p, i, t), q)) << "segment " << i << ", t = " << t;
        }
}

// Guards against: mixing the coordinates. Points on y = x give curve points on y = x exactly
// (each coordinate is the same sum of the same weights), and evenly spaced points on a line give
// that line at an even pace (t of the way along the segment).
TEST(Extremes, Task5_CollinearPoints) {
    const Points diagonal = {{0, 0}, {1, 1}, {10, 10}, {11, 11}, {30, 30}, {31.5, 31.5}};
    for (std::size_t i = 0; i < 3; ++i)
        for (double t : {0.1, 0.5, 0.9}) {
            const Point q = catmullRomUniform(diagonal, false, i, t);
            EXPECT_EQ(q.x, q.y) << "off y = x: segment " << i << ", t = " << t;
        }
    const Points even = {{0, 5}, {10, 5}, {20, 5}, {30, 5}, {40, 5}};
    for (double t : {0.25, 0.5, 0.75})
        EXPECT_TRUE(near(catmullRomUniform(even, false, 1, t), Point(20 + 10 * t, 5)))
            << "evenly spaced points on a line: the straight line, at an even pace";
}

// ---------------------------------------------------------------- Task 22.6

// Guards against: 0 / 0 where two points coincide (a knot interval of 0). The convention of
// splines.h: a quotient over an interval of 0 is 0. So with the points A, A, B, B, B, C, C:
// segment 0 (A, A, B, B) is the Hermite segment from A to B with both tangents 0, the smoothstep;
// segment 1 (A, B, B, B) stays at B; every point of every segment is finite.
TEST(Extremes, Task6_RepeatedPointsGiveZeroTangents) {
    const Point a(10, 10), b(40, 60), c(80, 20);
    const Points p = {a, a, b, b, b, c, c};
    for (double alpha : {0.5, 1.0}) {
        for (std::size_t i = 0; i < segmentCount(p.size(), false); ++i)
            for (double t : {0.0, 0.25, 0.5, 0.75, 1.0})
                ASSERT_TRUE(finite(catmullRom(p, false, alpha, i, t)))
                    << "alpha = " << alpha << ", segment " << i << ", t = " << t
                    << ": a difference quotient over an interval of 0 is 0, not NaN";
        for (double t : {0.25, 0.5, 0.75}) {
            EXPECT_TRUE(
                near(catmullRom(p, false, alpha, 0, t), a + (3 * t * t - 2 * t * t * t) * (b - a)))
                << "alpha = " << alpha << ": A, A, B, B is the segment from A to B with "
                << "tangents of length 0 (the doubled points' tangents), t = " << t;
            EXPECT_TRUE(near(catmullRom(p, false, alpha, 1, t), b))
                << "alpha = " << alpha << ": a segment between coincident points is that point";
        }
    }
}

// Guards against: testing the points (P == Q) instead of the interval for 0: points 1e-200 mm
// apart are different, but their distance squared underflows, so a length computed as
// sqrt(x^2 + y^2) is 0 while the difference is not.
TEST(Extremes, Task6_NearlyCoincidentPoints) {
    const Points p = {{0, 0}, {1e-200, 0}, {1e-200, 1e-200}, {40, 30}, {80, 60}, {80, 60 + 1e-300}};
    for (double alpha : {0.5, 1.0})
        for (std::size_t i = 0; i < segmentCount(p.size(), false); ++i)
            for (double t : {0.0, 0.5, 1.0}) {
                const Point q = catmullRom(p, false, alpha, i, t);
                EXPECT_TRUE(finite(q)) << "alpha = " << alpha << ", segment " << i << ", t = " << t;
                EXPECT_TRUE(q.x >= -1e-9 && q.x <= 80 + 1e-9) << "segment " << i << ": " << str(q);
            }
}

// Guards against: knots from the squared distances, or a centripetal formula that is not
// chordal at alpha = 1: with chordal knots, points on a line unevenly spaced give that line at
// an even pace in the knot parameter, t of the way along each segment, never doubling back (the
// uniform spline doubles back on the short segment from 10 to 11: up to 10.4, back to 9.6).
TEST(Extremes, Task6_CollinearChordalStaysOnTheSegment) {
    const Points diagonal = {{0, 0}, {1, 1}, {10, 10}, {11, 11}, {30, 30}, {31.5, 31.5}};
    for (std::size_t i = 0; i < segmentCount(diagonal.size(), false); ++i)
        for (double t : {0.0, 0.1, 0.5, 0.9, 1.0}) {
            const Point q = catmullRom(diagonal, false, 1.0, i, t);
            const Point want = (1 - t) * diagonal[i + 1] + t * diagonal[i + 2];
            EXPECT_TRUE(near(q, want, 1e-12))
                << "chordal, segment " << i << ", t = " << t
                << ": with knots spaced by the distances themselves (not their squares), "
                   "collinear points give the segment itself, at an even pace (§22.4.1)";
            EXPECT_EQ(q.x, q.y) << "off the line y = x";
        }
}

// ---------------------------------------------------------------- Task 22.7

// Guards against: a basis whose weights do not sum to one, which cannot reach a point. A point
// repeated three times is a point of the curve: the segment A, B, B, B ends at
// (B + 4 B + B) / 6 = B, with velocity (B - B) / 2 = 0. Collinear points keep it on their line.
TEST(Extremes, Task7_RepeatedAndCollinearPoints) {
    const Point b(40, 60);
    const Points p = {{10, 10}, b, b, b, {80, 20}, {120, 70}};
    EXPECT_TRUE(near(bspline(p, false, 0, 1.0), b, 1e-14))
        << "A, B, B, B: the segment ends at (B + 4 B + B) / 6 = B";
    EXPECT_TRUE(near(bspline(p, false, 1, 0.0), b, 1e-14)) << "B, B, B, C starts at B";
    for (std::size_t i = 0; i < segmentCount(p.size(), false); ++i)
        EXPECT_TRUE(finite(bspline(p, false, i, 0.5)));
    const Points diagonal = {{0, 0}, {1, 1}, {10, 10}, {11, 11}, {30, 30}};
    for (std::size_t i = 0; i < 2; ++i)
        for (double t : {0.1, 0.5, 0.9}) {
            const Point q = bspline(diagonal, false, i, t);
            EXPECT_EQ(q.x, q.y) << "off y = x: segment " << i << ", t = " << t;
        }
}

// Guards against: work per evaluation that grows with the points, or an index that wraps: every
// segment of a 100 000-segment B-spline starts at (P_i + 4 P_{i+1} + P_{i+2}) / 6.
TEST(Extremes, Task7_HundredThousandSegments) {
    const Points p = longWave(100003);
    double worst = 0;
    for (std::size_t i = 0; i < segmentCount(p.size(), false); ++i)
        worst = std::max(worst, glm::distance(bspline(p, false, i, 0.0),
                                              (p[i] + 4.0 * p[i + 1] + p[i + 2]) / 6.0));
    EXPECT_LE(worst, 1e-12);
}

// ---------------------------------------------------------------- Task 22.8

// Guards against: doubling the points a thousand times (out of memory, or a count that
// overflows to a small number): refused at once, saying why.
TEST(Extremes, Task8_VeryManyStepsAreRefusedAtOnce) {
    const Points square = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
    for (int steps : {19, 64, 1000, INT_MAX})
        expectRefused([&] { subdivide(square, true, steps); }, "kMaxPoints",
                      std::to_string(steps) + " closed steps on 4 points: more than kMaxPoints "
                                              "points must be refused with cg::InputError");
}

// The cap is exact: 4 closed points make 4 x 2^18 = kMaxPoints after 18 steps (allowed) and
// twice that after 19; 4 open points make 2^k + 3 after k steps: 2^19 + 3 allowed, and
// 2^20 + 3, three past the cap, refused.
TEST(Extremes, Task8_TheCapIsExact) {
    const Points square = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
    EXPECT_EQ(subdivide(square, true, 18).size(), kMaxPoints) << "exactly kMaxPoints is allowed";
    expectRefused([&] { subdivide(square, true, 19); }, "kMaxPoints", "4 x 2^19 closed points");
    EXPECT_EQ(subdivide(square, false, 19).size(), (std::size_t(1) << 19) + 3)
        << "open: 2n - 3 points a step";
    expectRefused([&] { subdivide(square, false, 20); }, "kMaxPoints",
                  "2^20 + 3 open points, three more than kMaxPoints");
}

// Guards against: growing a polygon that has no segment, and an index that wraps past the
// last point: fewer than 4 open or 3 closed points come back unchanged; 100 000 closed points
// subdivide twice to 400 000.
TEST(Extremes, Task8_FewAndManyPoints) {
    const Points three = {{0, 0}, {10, 0}, {10, 10}};
    expectPoints(subdivide(three, false, 5), three, "3 open points have no segment");
    expectPoints(subdivide({{1, 2}, {3, 4}}, true, 5), {{1, 2}, {3, 4}}, "2 closed points");
    expectPoints(subdivide({}, true, 1000), {}, "no points, any steps");
    const Points ring = longWave(100000);
    const Points fine = subdivide(ring, true, 2);
    ASSERT_EQ(fine.size(), 400000u);
    const Points once = oracleStep(ring, true);
    EXPECT_TRUE(near(fine.back(), oracleStep(once, true).back())) << "the wrap-around points";
}

// ---------------------------------------------------------------- bad input

TEST(BadInput, Task2_EmptyControlPolygonIsRefused) {
    expectRefused([] { deCasteljau({}, 0.5); }, "a Bezier curve with no control points");
}

TEST(BadInput, Task3_RefusesWhatHasNoCurve) {
    expectRefused([] { bezierBernstein({}, 0.5); }, "no control points");
    expectRefused([] { bernstein(-1, 0, 0.5); }, "degree -1");
}

TEST(BadInput, Task4_EmptyPolynomialsAreRefused) {
    expectRefused([] { bezierToPower({}); }, "no control points");
    expectRefused([] { horner({}, 0.5); }, "no coefficients");
}

TEST(BadInput, Task5_OutsideTheCurveIsRefused) {
    const Points wave = {{0, 0}, {10, 10}, {20, 0}, {30, 10}, {40, 0}};
    expectRefused([] { locateSegment(0, false, 0); }, "segments", "a curve with no segments");
    expectRefused([] { locateSegment(3, true, kNaN); }, "finite", "u = NaN");
    expectRefused([] { locateSegment(3, true, kInf); }, "finite", "u = infinity");
    expectRefused([] { locateSegment(3, false, -0.5); }, "outside", "open, u < 0");
    expectRefused([] { locateSegment(3, false, 3.5); }, "outside", "open, u > segments");
    expectRefused([&] { catmullRomUniform(wave, false, 2, 0.5); }, "segment", "segment 2 of 2");
    expectRefused([&] { catmullRomUniform(wave, false, 0, 1.5); }, "t = 1.5");
    expectRefused([&] { catmullRomUniform(wave, false, 0, kNaN); }, "t = NaN");
    expectRefused(
        [] {
            catmullRomUniform({{0, 0}, {1, 1}, {2, 0}}, false, 0, 0.5);
        },
        "segment", "3 open points have no segment");
}

TEST(BadInput, Task6_AlphaOutsideZeroToOneIsRefused) {
    const Points wave = {{0, 0}, {10, 10}, {20, 0}, {30, 10}, {40, 0}};
    for (double alpha : {-0.1, 1.5, kNaN})
        expectRefused([&] { catmullRom(wave, false, alpha, 0, 0.5); }, "alpha",
                      "alpha = " + std::to_string(alpha));
    expectRefused([&] { catmullRom(wave, false, 0.5, 5, 0.5); }, "segment", "segment 5 of 2");
    expectRefused([&] { catmullRom(wave, false, 0.5, 0, -0.5); }, "t = -0.5");
}

TEST(BadInput, Task7_OutsideTheCurveIsRefused) {
    const Points wave = {{0, 0}, {10, 10}, {20, 0}, {30, 10}, {40, 0}};
    expectRefused([&] { bspline(wave, false, 2, 0.5); }, "segment", "segment 2 of 2");
    expectRefused([&] { bspline(wave, true, 5, 0.5); }, "segment", "closed: segment 5 of 5");
    expectRefused([&] { bspline(wave, false, 0, kNaN); }, "t = NaN");
}

TEST(BadInput, Task8_NegativeStepsAreRefused) {
    expectRefused(
        [] {
            subdivide({{0, 0}, {1, 1}, {2, 0}, {3, 1}}, false, -1);
        },
        "steps", "-1 steps");
}
