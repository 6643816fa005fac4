// Lab 22-splines: unit and image tests. Test names carry the task ids of
// handouts/22-splines.md (Task1_ is Task 22.1). Expected values are worked out in the comments,
// or come from GLM's own spline functions (glm/gtx/spline.hpp: hermite, catmullRom, cubic) or
// the tests' own evaluations from the definitions (support.h), never from the solution.
#include "support.h"

using namespace splines;
using namespace sptest;

namespace {

// An open polygon of six points, off the grid, with a sharp turn.
const Points kWave = {{10, 20}, {30, 70}, {55, 35}, {80, 90}, {110, 25}, {140, 60}};
// A closed one, counter-clockwise.
const Points kPentagon = {{80, 100}, {40, 72}, {52, 24}, {108, 24}, {120, 72}};
const double kTs[] = {0.0, 0.1, 0.25, 1.0 / 3, 0.5, 0.7, 0.875, 1.0};

// The largest |got - want| over every segment and kTs, relative to the coordinates' size.
template <typename Got, typename Want>
double worstOver(std::size_t segments, const Got& got, const Want& want) {
    double worst = 0;
    for (std::size_t i = 0; i < segments; ++i)
        for (double t : kTs) {
            const Point w = want(i, t), g = got(i, t);
            worst = std::max(worst, finite(g) ? glm::distance(g, w) / size(w) : INFINITY);
        }
    return worst;
}

} // namespace

// ---------------------------------------------------------------- Task 22.1: Hermite

// H(0) = p0 and H(1) = p1 exactly (the other three weights are exactly 0 there); at t = 1/2 the
// weights are 1/2, 1/8, 1/2, -1/8: H(1/2) = (p0 + p1) / 2 + (v0 - v1) / 8.
TEST(Unit, Task1_HermiteExactValues) {
    const Point p0(2, 3), v0(8, 0), p1(10, 7), v1(0, -16);
    EXPECT_EQ(hermite(p0, v0, p1, v1, 0), p0) << "H(0) must be p0 (§22.3)";
    EXPECT_EQ(hermite(p0, v0, p1, v1, 1), p1) << "H(1) must be p1 (§22.3)";
    EXPECT_TRUE(near(hermite(p0, v0, p1, v1, 0.5), Point(7, 7), 1e-15))
        << "H(1/2) = (p0 + p1) / 2 + (v0 - v1) / 8 = (6, 5) + (1, 2): the weights of p0, v0, p1, "
           "v1 are 2t^3 - 3t^2 + 1, t^3 - 2t^2 + t, -2t^3 + 3t^2, t^3 - t^2 (§22.3)";
}

TEST(Unit, Task1_MatchesGlmHermite) {
    const Point p0(-3.5, 12), v0(40, -7.25), p1(91, 3), v1(-22, 60);
    for (double t : {0.0, 0.05, 0.2, 0.4, 0.5, 0.6, 0.75, 0.95, 1.0, -0.5, 1.5})
        EXPECT_TRUE(near(hermite(p0, v0, p1, v1, t), glmHermite(p0, v0, p1, v1, t)))
            << "t = " << t << ": not glm::hermite's point. The tangent weights are t^3 - 2t^2 + t "
            << "for v0 and t^3 - t^2 for v1 (§22.3): swapped, the curve leaves p0 along v1";
}

// The curve leaves p0 with velocity v0 and reaches p1 with velocity v1, with accelerations
// 6 (p1 - p0) - 4 v0 - 2 v1 and -6 (p1 - p0) + 2 v0 + 4 v1.
TEST(Unit, Task1_EndVelocitiesAreTheTangents) {
    const Point p0(0, 0), v0(30, 0), p1(20, 10), v1(0, -30);
    auto h = [&](double t) { return hermite(p0, v0, p1, v1, t); };
    const Jet a = jetAtStart(h), b = jetAtEnd(h);
    EXPECT_TRUE(near(a.d1, v0, 1e-10)) << "velocity at t = 0 must be v0 (§22.3)";
    EXPECT_TRUE(near(b.d1, v1, 1e-10)) << "velocity at t = 1 must be v1 (§22.3)";
    EXPECT_TRUE(near(a.d2, 6.0 * (p1 - p0) - 4.0 * v0 - 2.0 * v1, 1e-9));
    EXPECT_TRUE(near(b.d2, -6.0 * (p1 - p0) + 2.0 * v0 + 4.0 * v1, 1e-9));
}

// ---------------------------------------------------------------- Task 22.2: de Casteljau

TEST(Unit, Task2_CubicMatchesGlmHermite) {
    const Points cubic = {{10, 10}, {30, 90}, {100, 80}, {120, 20}};
    for (double t : kTs)
        EXPECT_TRUE(near(deCasteljau(cubic, t), bezierAsHermite(cubic, t)))
            << "t = " << t << ": a cubic Bezier curve is the Hermite segment from P_0 to P_3 "
            << "with tangents 3 (P_1 - P_0) and 3 (P_3 - P_2) (§22.3.1)";
}

// Degree 4 at t = 1/4, control points on the integers: every round's (3/4) a + (1/4) b is exact
// in binary, so de Casteljau gives the exact value, which the recursive definition gives too:
// (81 P_0 + 108 P_1 + 54 P_2 + 12 P_3 + P_4) / 256 = (5168, 5232) / 256 = (20.1875, 20.4375).
TEST(Unit, Task2_ExactValueAtAQuarter) {
    const Points quartic = {{0, 0}, {16, 32}, {48, 32}, {64, 0}, {80, 48}};
    EXPECT_EQ(deCasteljau(quartic, 0.25), Point(20.1875, 20.4375))
        << "de Casteljau's rounds are (1 - t) a + t b, a the left point of each pair; with t and "
           "1 - t swapped the curve runs backwards, B(1 - t) (§22.3.1)";
    EXPECT_EQ(deCasteljau(quartic, 0.25), bezierRecursive(quartic, 0.25));
    EXPECT_EQ(deCasteljau(quartic, 0.75), bezierRecursive(quartic, 0.75));
}

TEST(Unit, Task2_AnyDegree) {
    const Points one = {{3, 4}};
    EXPECT_EQ(deCasteljau(one, 0.3), one[0]) << "degree 0: the curve is the point";
    const Points two = {{0, 0}, {10, 20}};
    EXPECT_TRUE(near(deCasteljau(two, 0.3), Point(3, 6))) << "degree 1: the segment";
    Points many;
    for (int i = 0; i <= 11; ++i)
        many.push_back({10.0 * i, 50 + 40 * std::sin(1.3 * i)});
    for (double t : kTs)
        EXPECT_TRUE(near(deCasteljau(many, t), bezierRecursive(many, t)))
            << "degree 11, t = " << t << ": n rounds, each one point shorter (§22.3.1)";
}

// ---------------------------------------------------------------- Task 22.3: Bernstein

// B_{3,1}(1/2) = 3/8, B_{4,2}(1/2) = 6/16, B_{5,2}(1/4) = 10 (1/16) (27/64) = 270/1024,
// B_{6,3}(1/2) = 20/64, B_{7,0}(1/2) = 1/128, B_{5,5}(1/2) = 1/32: exact in binary.
TEST(Unit, Task3_BernsteinExactValues) {
    const char* hint = "B_{n,i}(t) = C(n, i) t^i (1 - t)^(n - i) with the binomial coefficient "
                       "C(n, i) = n! / (i! (n - i)!) (§22.3.1)";
    EXPECT_DOUBLE_EQ(bernstein(3, 1, 0.5), 3.0 / 8) << hint;
    EXPECT_DOUBLE_EQ(bernstein(4, 2, 0.5), 6.0 / 16) << hint;
    EXPECT_DOUBLE_EQ(bernstein(5, 2, 0.25), 270.0 / 1024) << hint;
    EXPECT_DOUBLE_EQ(bernstein(6, 3, 0.5), 20.0 / 64) << hint;
    EXPECT_DOUBLE_EQ(bernstein(7, 0, 0.5), 1.0 / 128) << hint;
    EXPECT_DOUBLE_EQ(bernstein(5, 5, 0.5), 1.0 / 32) << hint;
    EXPECT_EQ(bernstein(4, -1, 0.5), 0.0) << "i < 0: B_{n,i} is 0";
    EXPECT_EQ(bernstein(4, 5, 0.5), 0.0) << "i > n: B_{n,i} is 0";
}

TEST(Unit, Task3_BernsteinSumsToOne) {
    for (int n : {0, 1, 2, 3, 5, 8, 13, 20})
        for (double t : kTs) {
            double sum = 0;
            for (int i = 0; i <= n; ++i) {
                EXPECT_GE(bernstein(n, i, t), 0.0) << "B_{" << n << "," << i << "}(" << t << ")";
                sum += bernstein(n, i, t);
            }
            EXPECT_NEAR(sum, 1.0, 1e-14)
                << "the Bernstein polynomials of degree " << n << " must sum to 1 at t = " << t
                << " (the binomial theorem, (t + (1 - t))^n = 1)";
        }
}

TEST(Unit, Task3_SumIsTheBezierCurve) {
    const Points cubic = {{10, 10}, {30, 90}, {100, 80}, {120, 20}};
    for (double t : kTs)
        EXPECT_TRUE(near(bezierBernstein(cubic, t), bezierAsHermite(cubic, t)))
            << "cubic, t = " << t << " (§22.3.1)";
    Points many;
    for (int i = 0; i <= 9; ++i)
        many.push_back({12.0 * i, 60 + 50 * std::cos(0.9 * i)});
    for (double t : kTs)
        EXPECT_TRUE(near(bezierBernstein(many, t), bezierRecursive(many, t)))
            << "degree 9, t = " << t;
}

// ---------------------------------------------------------------- Task 22.4: power form

// A cubic: a_0 = P_0, a_1 = 3 (P_1 - P_0), a_2 = 3 (P_2 - 2 P_1 + P_0),
// a_3 = P_3 - 3 P_2 + 3 P_1 - P_0. With P = (0,0), (1,3), (4,4), (6,0): a_0 = (0,0), a_1 = (3,9),
// a_2 = (6,-6), a_3 = (-3,-3).
TEST(Unit, Task4_PowerCoefficientsExact) {
    expectPoints(bezierToPower({{0, 0}, {1, 3}, {4, 4}, {6, 0}}),
                 {{0, 0}, {3, 9}, {6, -6}, {-3, -3}},
                 "a_k = C(n, k) times the k-th forward difference of P_0, a_0 first (§22.2)", 0);
    // Degree 4, P = (0,0), (1,0), (3,0), (6,0), (10,0): differences 1, 2, 3, 4; then 1, 1, 1;
    // then 0, 0; then 0. a = (0, 4 x 1, 6 x 1, 4 x 0, 0) = (0, 4, 6, 0, 0): x(t) = 4t + 6t^2.
    expectPoints(bezierToPower({{0, 0}, {1, 0}, {3, 0}, {6, 0}, {10, 0}}),
                 {{0, 0}, {4, 0}, {6, 0}, {0, 0}, {0, 0}}, "degree 4: a_k = C(4, k) Delta^k P_0",
                 0);
}

// glm::cubic(a3, a2, a1, a0, s) is Horner's rule for a cubic: ((a3 s + a2) s + a1) s + a0.
TEST(Unit, Task4_HornerMatchesGlmCubic) {
    const Points a = {{1.5, -2}, {3, 7.25}, {-4, 0.5}, {2.25, -1}};
    for (double t : kTs)
        EXPECT_TRUE(near(horner(a, t), glm::cubic(a[3], a[2], a[1], a[0], t), 1e-15))
            << "t = " << t << ": the coefficients are a_0 first; Horner starts from a_n (§22.2)";
    EXPECT_EQ(horner({{5, 6}}, 0.7), Point(5, 6)) << "a constant";
    EXPECT_TRUE(near(horner({{1, 2}, {3, 4}, {5, 6}, {7, 8}, {9, 10}}, 0.5),
                     Point(1 + 1.5 + 1.25 + 0.875 + 0.5625, 2 + 2 + 1.5 + 1 + 0.625)))
        << "a quartic at t = 1/2: sum of a_k / 2^k";
}

TEST(Unit, Task4_PowerFormIsTheBezierCurve) {
    const Points cubic = {{10, 10}, {30, 90}, {100, 80}, {120, 20}};
    const Points a = bezierToPower(cubic);
    for (double t : kTs)
        EXPECT_TRUE(near(horner(a, t), bezierAsHermite(cubic, t)))
            << "cubic, t = " << t << ": Horner on the power coefficients is the same curve";
}

// ---------------------------------------------------------------- Task 22.5: Catmull-Rom

TEST(Unit, Task5_LocatesSegments) {
    auto expectAt = [](SegmentParameter got, std::size_t i, double t, const std::string& what) {
        EXPECT_EQ(got.segment, i) << what;
        EXPECT_EQ(got.t, t) << what;
    };
    expectAt(locateSegment(3, false, 2.25), 2, 0.25, "open, u = 2.25: segment 2 at t = 1/4");
    expectAt(locateSegment(3, false, 0.0), 0, 0.0, "open, u = 0");
    expectAt(locateSegment(5, true, 7.5), 2, 0.5, "closed, period 5: u = 7.5 is u = 2.5");
    expectAt(locateSegment(5, true, -0.25), 4, 0.75, "closed: u = -1/4 is u = 4.75");
}

TEST(Unit, Task5_MatchesGlmCatmullRom) {
    for (bool closed : {false, true}) {
        const Points& p = closed ? kPentagon : kWave;
        const double worst = worstOver(
            segmentCount(p.size(), closed),
            [&](std::size_t i, double t) { return catmullRomUniform(p, closed, i, t); },
            [&](std::size_t i, double t) { return glmCatmullRom(p, i, t); });
        EXPECT_LE(worst, 1e-12)
            << (closed ? "closed" : "open")
            << ": not glm::catmullRom. Segment i is the Hermite segment from P_{i+1} to P_{i+2} "
               "with the tangents (P_{i+2} - P_i) / 2 and (P_{i+3} - P_{i+1}) / 2: half the chord "
               "between the neighbours, not a quarter, not the whole (§22.4)";
    }
}

// At t = 1/2 the Hermite weights are 1/2, 1/8, 1/2, -1/8, so with the tangents
// (P_2 - P_0) / 2 and (P_3 - P_1) / 2 the middle is (-P_0 + 9 P_1 + 9 P_2 - P_3) / 16.
TEST(Unit, Task5_ExactMidpointAndEnds) {
    const Points p = {{0, 0}, {16, 32}, {48, 32}, {64, 0}};
    EXPECT_TRUE(near(catmullRomUniform(p, false, 0, 0.5), Point(32, 36), 1e-15))
        << "(-P_0 + 9 P_1 + 9 P_2 - P_3) / 16 = (512, 576) / 16 (§22.4)";
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(catmullRomUniform(kWave, false, i, 0), kWave[i + 1])
            << "segment " << i << " starts at P_" << i + 1 << ": the spline passes through it";
        EXPECT_EQ(catmullRomUniform(kWave, false, i, 1), kWave[i + 2])
            << "segment " << i << " ends at P_" << i + 2;
    }
}

TEST(Unit, Task5_IsC1NotC2AtTheJoints) {
    for (bool closed : {false, true}) {
        const Points& p = closed ? kPentagon : kWave;
        const JointJumps j =
            jointJumps([&](std::size_t i, double t) { return catmullRomUniform(p, closed, i, t); },
                       segmentCount(p.size(), closed), closed);
        EXPECT_LE(j.position, 1e-12) << "the segments must meet (C0) at the points (§22.4)";
        EXPECT_LE(j.velocity, 1e-9) << "both segments at a joint have the tangent of that point "
                                       "(C1): each tangent is computed from the point's "
                                       "neighbours alone (§22.4)";
        EXPECT_GT(j.acceleration, 1.0) << "the uniform Catmull-Rom spline is C1, not C2: a joint "
                                          "with no jump in acceleration at all is suspicious";
    }
}

// cusp.txt: P_0 = (36, 30), P_1 = (76, 80), P_2 = (84, 80), P_3 = (124, 30). The velocity at
// t = 1/2 is 3/2 (P_2 - P_1) - (m_1 + m_2) / 4 = (12, 0) - ((44, 25) + (44, -25)) / 4 = (0, 0).
TEST(Unit, Task5_UniformSplineHasACuspHere) {
    const Points p = dataPoints("cusp.txt");
    const Point v = velocityAt([&](double t) { return catmullRomUniform(p, false, 0, t); }, 0.5);
    EXPECT_LE(glm::length(v), 1e-10) << "the uniform spline of cusp.txt stops dead at t = 1/2 "
                                        "(a cusp); got velocity "
                                     << str(v);
}

// ---------------------------------------------------------------- Task 22.6: parameterized

TEST(Unit, Task6_AlphaZeroIsTheUniformSpline) {
    const double worst = worstOver(
        segmentCount(kWave.size(), false),
        [&](std::size_t i, double t) { return catmullRom(kWave, false, 0.0, i, t); },
        [&](std::size_t i, double t) { return glmCatmullRom(kWave, i, t); });
    EXPECT_LE(worst, 1e-12) << "alpha = 0 makes every interval 1 and the tangents (P_{i+2} - P_i) "
                               "/ 2: glm::catmullRom (§22.4.1)";
}

TEST(Unit, Task6_CentripetalMatchesBarryGoldman) {
    for (bool closed : {false, true}) {
        const Points& p = closed ? kPentagon : kWave;
        const double worst = worstOver(
            segmentCount(p.size(), closed),
            [&](std::size_t i, double t) { return catmullRom(p, closed, 0.5, i, t); },
            [&](std::size_t i, double t) { return barryGoldman(p, 0.5, i, t); });
        EXPECT_LE(worst, 1e-12)
            << (closed ? "closed" : "open")
            << ", alpha = 1/2: not the centripetal spline. The intervals are the distances to "
               "the power alpha, |P_{j+1} - P_j|^(1/2): the exponent applies to the distance, "
               "not to the squared distance (§22.4.1)";
    }
}

TEST(Unit, Task6_ChordalMatchesBarryGoldman) {
    for (double alpha : {1.0, 0.25, 0.75}) {
        const double worst = worstOver(
            segmentCount(kWave.size(), false),
            [&](std::size_t i, double t) { return catmullRom(kWave, false, alpha, i, t); },
            [&](std::size_t i, double t) { return barryGoldman(kWave, alpha, i, t); });
        EXPECT_LE(worst, 1e-12) << "alpha = " << alpha
                                << ": the intervals d_j = |P_{j+1} - P_j|^alpha and the tangents "
                                   "m_1, m_2 of splines.h (§22.4.1)";
    }
}

// polyline.txt's short edge at the top, between two long ones: the uniform spline loops there
// (its tangents, half the long chords, are far longer than the edge), the centripetal one does
// not; and where the uniform one has a cusp (cusp.txt), the centripetal one keeps moving.
TEST(Unit, Task6_CentripetalHasNoLoopAndNoCusp) {
    const Points p = dataPoints("polyline.txt");
    const std::size_t s = segmentCount(p.size(), false);
    const int uniform = crossings(
        sampled(s, [&](std::size_t i, double t) { return catmullRomUniform(p, false, i, t); }));
    const int centripetal = crossings(
        sampled(s, [&](std::size_t i, double t) { return catmullRom(p, false, 0.5, i, t); }));
    EXPECT_GE(uniform, 1) << "the uniform spline of polyline.txt crosses itself (Task 22.5)";
    EXPECT_EQ(centripetal, 0) << "the centripetal spline never loops within a segment";
    const Points c = dataPoints("cusp.txt");
    double slowest = INFINITY;
    for (double t = 0.0625; t < 1; t += 0.0625)
        slowest = std::min(
            slowest,
            glm::length(velocityAt([&](double s) { return catmullRom(c, false, 0.5, 0, s); }, t)));
    EXPECT_GT(slowest, 4.0) << "the centripetal spline of cusp.txt has no cusp: its speed stays "
                               "well above 0 (in mm per unit t, over an 8 mm segment)";
}

// In its own t each segment is d_1 (its interval) long in the knot parameter, so dP/dknot is the
// segment's velocity over d_1: that is the same on both sides of a joint (C1 in the knots), while
// the velocities in t differ by the ratio of the intervals.
TEST(Unit, Task6_IsC1InTheKnotParameter) {
    for (double alpha : {0.5, 1.0}) {
        const std::size_t s = segmentCount(kWave.size(), false);
        for (std::size_t i = 1; i < s; ++i) {
            const double before = std::pow(glm::distance(kWave[i], kWave[i + 1]), alpha);
            const double after = std::pow(glm::distance(kWave[i + 1], kWave[i + 2]), alpha);
            const Jet a =
                jetAtEnd([&](double t) { return catmullRom(kWave, false, alpha, i - 1, t); });
            const Jet b =
                jetAtStart([&](double t) { return catmullRom(kWave, false, alpha, i, t); });
            EXPECT_TRUE(near(a.p, b.p)) << "the segments must meet at P_" << i + 1;
            EXPECT_TRUE(near(a.d1 / before, b.d1 / after, 1e-9))
                << "alpha = " << alpha << ", joint at P_" << i + 1
                << ": the curve's velocity in the knot parameter must not jump; each tangent is "
                   "scaled by its own segment's interval d_1 (§22.4.1)";
        }
    }
}

// ---------------------------------------------------------------- Task 22.7: B-spline

// t = 0: (1, 4, 1, 0) / 6; t = 1: (0, 1, 4, 1) / 6; t = 1/2: (1, 23, 23, 1) / 48.
TEST(Unit, Task7_BasisExactValues) {
    const char* hint = "b_0 = (1 - t)^3 / 6, b_1 = (3t^3 - 6t^2 + 4) / 6, "
                       "b_2 = (-3t^3 + 3t^2 + 3t + 1) / 6, b_3 = t^3 / 6 (§22.5)";
    const std::array<std::array<double, 4>, 3> want = {
        {{1.0 / 6, 4.0 / 6, 1.0 / 6, 0},
         {0, 1.0 / 6, 4.0 / 6, 1.0 / 6},
         {1.0 / 48, 23.0 / 48, 23.0 / 48, 1.0 / 48}}};
    const double ts[] = {0, 1, 0.5};
    for (int k = 0; k < 3; ++k) {
        const std::array<double, 4> weights = bsplineBasis(ts[k]);
        for (int j = 0; j < 4; ++j)
            EXPECT_NEAR(weights[std::size_t(j)], want[std::size_t(k)][std::size_t(j)], 1e-15)
                << "b_" << j << "(" << ts[k] << "): " << hint;
    }
}

TEST(Unit, Task7_BasisSumsToOne) {
    for (double t : {0.0, 0.05, 0.2, 0.3, 0.5, 0.6, 0.8, 0.99, 1.0}) {
        const std::array<double, 4> weights = bsplineBasis(t);
        EXPECT_NEAR(weights[0] + weights[1] + weights[2] + weights[3], 1.0, 1e-15)
            << "t = " << t << ": the four B-spline weights must sum to one, or moving every "
            << "point by the same offset does not move the curve by it (§22.5)";
        for (double w : weights)
            EXPECT_GE(w, 0.0) << "t = " << t << ": a B-spline weight is never negative";
    }
}

TEST(Unit, Task7_MatchesGlmHermiteAndCubic) {
    for (bool closed : {false, true}) {
        const Points& p = closed ? kPentagon : kWave;
        const std::size_t s = segmentCount(p.size(), closed);
        auto mine = [&](std::size_t i, double t) { return bspline(p, closed, i, t); };
        EXPECT_LE(
            worstOver(s, mine, [&](std::size_t i, double t) { return bsplineAsHermite(p, i, t); }),
            1e-12)
            << (closed ? "closed" : "open")
            << ": segment i runs from (P_i + 4 P_{i+1} + P_{i+2}) / 6 to (P_{i+1} + 4 P_{i+2} + "
               "P_{i+3}) / 6, with velocities (P_{i+2} - P_i) / 2 and (P_{i+3} - P_{i+1}) / 2 "
               "(§22.5)";
        EXPECT_LE(
            worstOver(s, mine, [&](std::size_t i, double t) { return bsplineAsCubic(p, i, t); }),
            1e-12)
            << "not glm::cubic on the B-spline's power coefficients (§22.5)";
    }
}

TEST(Unit, Task7_IsC2AtTheJoints) {
    for (bool closed : {false, true}) {
        const Points& p = closed ? kPentagon : kWave;
        const JointJumps j =
            jointJumps([&](std::size_t i, double t) { return bspline(p, closed, i, t); },
                       segmentCount(p.size(), closed), closed);
        EXPECT_LE(j.position, 1e-12) << "segments must meet (C0)";
        EXPECT_LE(j.velocity, 1e-9) << "no jump in velocity (C1)";
        EXPECT_LE(j.acceleration, 1e-8) << "the uniform cubic B-spline is C2: no jump in "
                                           "acceleration at a joint either (§22.5)";
    }
}

// ---------------------------------------------------------------- Task 22.8: subdivision

// The open polygon (0,0), (8,0), (8,8), (0,8): E_0 = (4,0), V_1 = ((0,0) + 6 (8,0) + (8,8)) / 8
// = (7,1), E_1 = (8,4), V_2 = ((8,0) + 6 (8,8) + (0,8)) / 8 = (7,7), E_2 = (4,8).
TEST(Unit, Task8_OneStepExactPoints) {
    expectPoints(subdivideStep({{0, 0}, {8, 0}, {8, 8}, {0, 8}}, false),
                 {{4, 0}, {7, 1}, {8, 4}, {7, 7}, {4, 8}},
                 "open: E_0, V_1, E_1, V_2, E_2, with E_j = (P_j + P_{j+1}) / 2 and V_j = (P_{j-1} "
                 "+ 6 P_j + P_{j+1}) / 8, weights 1/8, 6/8, 1/8 (§22.6)",
                 0);
    // Closed, the same square: E_0, V_1, E_1, V_2, E_2, V_3, E_3 = (0,4), V_0 = (1,1).
    expectPoints(subdivideStep({{0, 0}, {8, 0}, {8, 8}, {0, 8}}, true),
                 {{4, 0}, {7, 1}, {8, 4}, {7, 7}, {4, 8}, {1, 7}, {0, 4}, {1, 1}},
                 "closed: 2n points, E_0 first and V_0 last (§22.6)", 0);
}

// The new polygon's B-spline is the old one's, with twice the segments: new segment 2i + k at s
// is old segment i at (k + s) / 2 (both by the tests' own B-spline, GLM's Hermite form).
TEST(Unit, Task8_SameCurveTwiceTheSegments) {
    for (bool closed : {false, true}) {
        const Points& p = closed ? kPentagon : kWave;
        const Points q = subdivideStep(p, closed);
        ASSERT_EQ(segmentCount(q.size(), closed), 2 * segmentCount(p.size(), closed))
            << (closed ? "closed: 2n points" : "open: 2n - 3 points") << "; got " << str(q);
        double worst = 0;
        for (std::size_t j = 0; j < segmentCount(q.size(), closed); ++j)
            for (double s : kTs)
                worst = std::max(
                    worst, glm::distance(bsplineAsHermite(q, j, s),
                                         bsplineAsHermite(p, j / 2, (double(j % 2) + s) / 2)));
        EXPECT_LE(worst, 1e-12) << (closed ? "closed" : "open")
                                << ": the subdivided polygon's B-spline must be the original's "
                                   "(§22.6); its points must come in the order E_0, V_1, E_1, ...";
    }
}

TEST(Unit, Task8_RepeatsOnTheLastResult) {
    for (bool closed : {false, true})
        for (int steps : {0, 1, 3, 5}) {
            const Points& p = closed ? kPentagon : kWave;
            Points want = p;
            for (int k = 0; k < steps; ++k)
                want = oracleStep(want, closed);
            expectPoints(subdivide(p, closed, steps), want,
                         std::to_string(steps) + " steps, each on the last result (§22.6)");
        }
}

// Point m of the polygon after k steps (one with two neighbours) belongs at u = (m - 1) / 2^k,
// and its distance from that curve point, |Q_{m-1} - 2 Q_m + Q_{m+1}| / 6, shrinks four times a
// step: the polygons converge to the B-spline, quadratically in the spacing.
TEST(Unit, Task8_ConvergesToTheBSplineFourTimesPerStep) {
    for (bool closed : {false, true}) {
        const Points& p = closed ? kPentagon : kWave;
        const std::size_t segments = segmentCount(p.size(), closed);
        double previous = 0;
        for (int k = 0; k <= 8; ++k) {
            const Points q = subdivide(p, closed, k);
            double worst = 0;
            for (std::size_t m = closed ? 0 : 1; m + (closed ? 0 : 1) < q.size(); ++m) {
                double u = (double(m) - 1) * std::ldexp(1.0, -k);
                if (u < 0) u += double(segments);
                const std::size_t i = std::min(std::size_t(u), segments - 1);
                worst = std::max(worst, glm::distance(q[m], bsplineAsHermite(p, i, u - double(i))));
            }
            if (k > 0) {
                EXPECT_NEAR(previous / worst, 4.0, 0.05)
                    << (closed ? "closed" : "open") << ", step " << k
                    << ": the distance to the B-spline must shrink 4 times a step (§22.6)";
            }
            previous = worst;
        }
        EXPECT_LT(previous, 1e-3) << "after 8 steps the points are within a micrometre";
    }
}

// ---------------------------------------------------------------- images

TEST(Images, Task2_Bezier) {
    cg::testing::expectMatchesReference(
        "bezier", picture(dataPoints("polyline.txt"), Curve::Bezier, false), kPictureHint);
}

TEST(Images, Task5_CatmullRom) {
    cg::testing::expectMatchesReference(
        "catmull_rom", picture(dataPoints("polyline.txt"), Curve::CatmullRom, false), kPictureHint);
}

TEST(Images, Task6_Parameterizations) {
    cg::testing::expectMatchesReference(
        "parameterizations", picture(dataPoints("polyline.txt"), Curve::Parameterizations, false),
        kPictureHint);
}

TEST(Images, Task7_ClosedBSpline) {
    cg::testing::expectMatchesReference(
        "bspline_closed", picture(dataPoints("blob.txt"), Curve::BSpline, true), kPictureHint);
}

TEST(Images, Task8_Subdivision) {
    cg::testing::expectMatchesReference(
        "subdivision", picture(dataPoints("polyline.txt"), Curve::Subdivision, false, 2),
        kPictureHint);
}
