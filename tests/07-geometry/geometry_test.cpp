// Tests of lab 07-geometry. Suites: Unit (each task against values worked out by hand, in the
// comments), Images (pictures drawn through the student's functions against references made by
// the solution) and, in extremes_test.cpp, Extremes. Test names carry the task id (Task3_ =
// Task 07.3) so that a failure points at its paragraph of the handout.
#include "cg/testing.h"
#include "geometry.h"
#include "geometry_testing.h"
#include "pictures.h"
#include <cmath>
#include <gtest/gtest.h>

using namespace geometry;

namespace {

// A polygon in the shape of a U, counter-clockwise: 6 wide, 5 tall, with a notch 2 wide and
// 3 deep cut from the top middle. Area 6 * 5 - 2 * 3 = 24.
const Polygon kU{{0, 0}, {6, 0}, {6, 5}, {4, 5}, {4, 2}, {2, 2}, {2, 5}, {0, 5}};

const Polygon kSquare{{0, 0}, {4, 0}, {4, 4}, {0, 4}}; // counter-clockwise

Polygon reversed(Polygon p) {
    return Polygon(p.rbegin(), p.rend());
}

} // namespace

// ---------------------------------------------------------------- Task 07.1: lines

// Direction (3, 4) through (1, 2): the quarter turn counter-clockwise is (-4, 3), and
// offset = dot((-4, 3), (1, 2)) = -4 + 6 = 2.
TEST(Unit, Task1_ImplicitFormTurnsTheDirectionAQuarterTurn) {
    const ImplicitLine2 l = implicitForm({{1, 2}, {3, 4}});
    EXPECT_EQ(l.normal, glm::dvec2(-4, 3))
        << "the normal is the direction turned a quarter turn counter-clockwise, (-d.y, d.x), "
           "not normalized (§7.6)";
    EXPECT_EQ(l.offset, 2.0) << "offset = dot(normal, point) (§7.6)";
}

// Every point point + t direction satisfies dot(n, X) == offset, and a point on the left of
// the direction (point plus the direction turned counter-clockwise) gives a positive value.
TEST(Unit, Task1_ImplicitFormHoldsAlongTheLine) {
    const Line2 line{{-1.5, 0.25}, {2, -0.5}};
    const ImplicitLine2 l = implicitForm(line);
    for (double t : {-3.0, 0.0, 0.5, 7.0}) {
        const glm::dvec2 x = line.point + t * line.direction;
        EXPECT_NEAR(glm::dot(l.normal, x) - l.offset, 0.0, 1e-12) << "t = " << t << " (§7.6)";
    }
    const glm::dvec2 left = line.point + glm::dvec2(0.5, 2); // (2, -0.5) turned a quarter left
    EXPECT_GT(glm::dot(l.normal, left) - l.offset, 0.0)
        << "points left of the direction must give dot(n, X) - offset > 0: turn the direction "
           "counter-clockwise, (-d.y, d.x), not clockwise (§7.6)";
}

// y = x meets the line through (2, 0) going up and to the left at (1, 1): s = 1 along (1, 1),
// t = 1 along (-1, 1).
TEST(Unit, Task1_ParametricLinesMeet) {
    const LineIntersection r = intersectLines(Line2{{0, 0}, {1, 1}}, Line2{{2, 0}, {-1, 1}});
    ASSERT_EQ(r.relation, LineRelation::Meet) << "these lines cross at a right angle (§7.7)";
    EXPECT_NEAR(r.s, 1.0, 1e-15);
    EXPECT_NEAR(r.t, 1.0, 1e-15);
    EXPECT_NEAR(r.point.x, 1.0, 1e-15);
    EXPECT_NEAR(r.point.y, 1.0, 1e-15);
}

// s and t are measured in lengths of each line's own direction: with a's direction doubled the
// same point (1, 1) is at s = 1/2; with b's direction reversed and halved, at t = -2.
TEST(Unit, Task1_ParametersAreInLengthsOfEachDirection) {
    const LineIntersection r = intersectLines(Line2{{0, 0}, {2, 2}}, Line2{{2, 0}, {0.5, -0.5}});
    ASSERT_EQ(r.relation, LineRelation::Meet);
    const char* why = "solve a.point + s a.direction == b.point + t b.direction exactly as "
                      "given: do not normalize the directions (§7.7)";
    EXPECT_NEAR(r.s, 0.5, 1e-15) << why;
    EXPECT_NEAR(r.t, -2.0, 1e-15) << why;
    EXPECT_NEAR(glm::distance(r.point, glm::dvec2(1, 1)), 0.0, 1e-15);
}

// A vertical line has no slope: x = 3 (through (3, -1), going up) meets y = 2x at (3, 6).
// Code built on y = m x + b fails here (§7.6: why the book avoids that form).
TEST(Unit, Task1_VerticalLinesMeetToo) {
    const LineIntersection r = intersectLines(Line2{{3, -1}, {0, 1}}, Line2{{0, 0}, {1, 2}});
    ASSERT_EQ(r.relation, LineRelation::Meet) << "a vertical line is a line like any other: "
                                                 "work with directions, not slopes (§7.6)";
    EXPECT_NEAR(glm::distance(r.point, glm::dvec2(3, 6)), 0.0, 1e-14);
    EXPECT_NEAR(r.s, 7.0, 1e-14); // from (3, -1), 7 steps of (0, 1)
    EXPECT_NEAR(r.t, 3.0, 1e-14);
}

// Directions (1, 2) and (-2, -4) are parallel (opposite, and of different lengths); (1, 0) is
// not on the first line, so the two lines never meet.
TEST(Unit, Task1_ParallelLinesDoNotMeet) {
    const LineIntersection r = intersectLines(Line2{{0, 0}, {1, 2}}, Line2{{1, 0}, {-2, -4}});
    EXPECT_EQ(r.relation, LineRelation::Parallel)
        << "d x e == 0: parallel; b.point is off line a, so not the same line (§7.7)";
}

// (3, 6) lies on the line through the origin along (1, 2): the same line, whatever the
// directions' lengths and senses; so is a line compared with itself.
TEST(Unit, Task1_TheSameLineTwiceIsCoincident) {
    const char* why = "parallel directions and b.point on line a: Coincident (§7.7)";
    EXPECT_EQ(intersectLines(Line2{{0, 0}, {1, 2}}, Line2{{3, 6}, {-0.5, -1}}).relation,
              LineRelation::Coincident)
        << why;
    const Line2 l{{0.25, -7}, {3, 1}};
    EXPECT_EQ(intersectLines(l, l).relation, LineRelation::Coincident) << why;
}

// x + y = 2 and x - y = 0 meet at (1, 1); 3x = 6 and 2y = -1 at (2, -1/2).
TEST(Unit, Task1_ImplicitLinesMeet) {
    const auto p = intersectLines(ImplicitLine2{{1, 1}, 2}, ImplicitLine2{{1, -1}, 0});
    ASSERT_TRUE(p.has_value()) << "these lines are perpendicular (§7.7)";
    EXPECT_NEAR(glm::distance(*p, glm::dvec2(1, 1)), 0.0, 1e-15);
    const auto q = intersectLines(ImplicitLine2{{3, 0}, 6}, ImplicitLine2{{0, 2}, -1});
    ASSERT_TRUE(q.has_value());
    EXPECT_NEAR(glm::distance(*q, glm::dvec2(2, -0.5)), 0.0, 1e-15)
        << "solve dot(na, X) == ca and dot(nb, X) == cb together, e.g. by Cramer's rule (§7.7)";
}

// x + 2y = 1 and -2x - 4y = 5 have parallel normals: no point; x + 2y = 1 written twice (the
// second time doubled) is one line: still no single point.
TEST(Unit, Task1_ImplicitParallelLinesDoNotMeet) {
    EXPECT_FALSE(intersectLines(ImplicitLine2{{1, 2}, 1}, ImplicitLine2{{-2, -4}, 5}))
        << "parallel normals: the lines are parallel, return nullopt (§7.7)";
    EXPECT_FALSE(intersectLines(ImplicitLine2{{1, 2}, 1}, ImplicitLine2{{2, 4}, 2}))
        << "the same line twice has no single meeting point (§7.7)";
}

// The two forms describe the same lines, so they must find the same point.
TEST(Unit, Task1_BothFormsFindTheSamePoint) {
    const Line2 pairs[][2] = {{{{0.5, -1}, {2, 1}}, {{-3, 2}, {1, -4}}},
                              {{{10, 10}, {-1, 0.25}}, {{0, 0}, {0.3, 0.7}}},
                              {{{-2, 5}, {0, -3}}, {{1, 1}, {-5, 0.5}}}};
    for (const auto& pair : pairs) {
        const LineIntersection r = intersectLines(pair[0], pair[1]);
        const auto p = intersectLines(implicitForm(pair[0]), implicitForm(pair[1]));
        ASSERT_EQ(r.relation, LineRelation::Meet);
        ASSERT_TRUE(p.has_value());
        EXPECT_NEAR(glm::distance(r.point, *p), 0.0, 1e-12 * std::max(1.0, glm::length(r.point)))
            << "the parametric and the implicit form of the same two lines disagree (§7.7)";
        // And the point is on both lines.
        EXPECT_NEAR(glm::distance(r.point, pair[1].point + r.t * pair[1].direction), 0.0, 1e-12);
    }
}

// ---------------------------------------------------------------- Task 07.2: ray-plane

// Straight up the z axis to the plane z = 2 (given by the point (5, -3, 2)): t = 2.
TEST(Unit, Task2_RayMeetsThePlaneAhead) {
    const auto t = intersectRayPlane(Ray{{0, 0, 0}, {0, 0, 1}}, Plane{{5, -3, 2}, {0, 0, 1}});
    ASSERT_TRUE(t.has_value()) << "t dot(n, d) == dot(n, Q - P) (§7.8.1)";
    EXPECT_DOUBLE_EQ(*t, 2.0);
}

// From (1, 0, 0) along (1, 1, 1), not unit length, to z = 3 with the normal (0, 0, -2) (not
// unit, facing the other way): z = t = 3, at (4, 3, 3). Neither length nor side changes t.
TEST(Unit, Task2_ObliqueRayAndAnyNormal) {
    const auto t = intersectRayPlane(Ray{{1, 0, 0}, {1, 1, 1}}, Plane{{0, 0, 3}, {0, 0, -2}});
    ASSERT_TRUE(t.has_value()) << "the normal's length and direction must not matter (§7.8.1)";
    EXPECT_DOUBLE_EQ(*t, 3.0) << "t is in lengths of the ray's direction: do not normalize it";
}

// From z = 5 going up, the plane z = 2 is behind: t = -3 is not on the ray.
TEST(Unit, Task2_PlaneBehindTheOriginIsNotHit) {
    EXPECT_FALSE(intersectRayPlane(Ray{{0, 0, 5}, {0, 0, 1}}, Plane{{0, 0, 2}, {0, 0, 1}}))
        << "t < 0: the plane is behind the ray's origin, no hit (§7.8.1)";
}

// A ray starting on the plane meets it at t = 0, its origin.
TEST(Unit, Task2_OriginOnThePlaneHitsAtZero) {
    const auto t = intersectRayPlane(Ray{{1, 2, 2}, {0.5, 0, 1}}, Plane{{0, 0, 2}, {0, 0, 1}});
    ASSERT_TRUE(t.has_value()) << "t = 0 is on the ray (t >= 0) (§7.8.1)";
    EXPECT_EQ(*t, 0.0);
}

// Along x above the plane z = 2: it never comes down.
TEST(Unit, Task2_ParallelRayMissesThePlane) {
    EXPECT_FALSE(intersectRayPlane(Ray{{0, 0, 3}, {1, 0, 0}}, Plane{{0, 0, 2}, {0, 0, 1}}))
        << "dot(n, d) == 0: the ray is parallel to the plane; test that before dividing (§7.8.1)";
}

// ---------------------------------------------------------------- Task 07.3: ray-sphere

namespace {
template <typename T>
void expectHits(const SphereHits<T>& h, double tNear, double tFar, const char* why) {
    ASSERT_TRUE(h.hit) << why;
    EXPECT_NEAR(double(h.tNear), tNear, 1e-6 * std::max(1.0, std::fabs(tNear))) << why;
    EXPECT_NEAR(double(h.tFar), tFar, 1e-6 * std::max(1.0, std::fabs(tFar))) << why;
}
} // namespace

// From the origin along +z at the unit sphere centred at (0, 0, 5): in at 4, out at 6; in
// float and in double, from the one template.
TEST(Unit, Task3_RaySphereHitsAtTwoPoints) {
    const char* why = "|P + t d - C|^2 = r^2 is a quadratic in t; its two roots, smaller first "
                      "(§7.8.2)";
    expectHits(
        intersectRaySphere(RayT<double>{{0, 0, 0}, {0, 0, 1}}, SphereT<double>{{0, 0, 5}, 1}), 4, 6,
        why);
    expectHits(intersectRaySphere(RayT<float>{{0, 0, 0}, {0, 0, 1}}, SphereT<float>{{0, 0, 5}, 1}),
               4, 6, why);
}

// The direction (0, 0, 2) is two units long, so the same crossings are at t = 2 and 3.
TEST(Unit, Task3_DirectionNeedNotBeUnitLength) {
    expectHits(intersectRaySphere(Ray{{0, 0, 0}, {0, 0, 2}}, Sphere{{0, 0, 5}, 1}), 2, 3,
               "t is in lengths of the direction: keep a = dot(d, d) in the quadratic, do not "
               "assume it is 1 (§7.8.2)");
}

// Along (1, 2, 2), three long, the centre (3, 6, 6) is at t = 3, and a radius of 3 is one
// step of the direction: t = 2 and 4.
TEST(Unit, Task3_OffAxisRay) {
    expectHits(intersectRaySphere(Ray{{0, 0, 0}, {1, 2, 2}}, Sphere{{3, 6, 6}, 3}), 2, 4,
               "a = d.d = 9, the centre at t = d.(C - P) / a = 3, half chord r / |d| = 1 "
               "(§7.8.2)");
}

// The sphere centred at (0, 2, 5) with radius 1 is 2 away from the z axis: no crossing.
TEST(Unit, Task3_RayBesideTheSphereMisses) {
    EXPECT_FALSE(intersectRaySphere(Ray{{0, 0, 0}, {0, 0, 1}}, Sphere{{0, 2, 5}, 1}).hit)
        << "a negative discriminant means the line passes beside the sphere (§7.8.2)";
    EXPECT_FALSE(
        intersectRaySphere(RayT<float>{{0, 0, 0}, {0, 0, 1}}, SphereT<float>{{0, 2, 5}, 1}).hit);
}

// The line x = 1, y = 0 grazes the unit sphere about (0, 0, 5) at (1, 0, 5): one point, t = 5.
TEST(Unit, Task3_TangentRayTouchesOnce) {
    expectHits(intersectRaySphere(Ray{{1, 0, 0}, {0, 0, 1}}, Sphere{{0, 0, 5}, 1}), 5, 5,
               "a zero discriminant is a tangent: one point, tNear == tFar (§7.8.2)");
}

// From the centre itself: the line leaves the sphere at t = -1 behind and t = +1 ahead.
TEST(Unit, Task3_OriginInsideGivesRootsOfBothSigns) {
    expectHits(intersectRaySphere(Ray{{0, 0, 5}, {0, 0, 1}}, Sphere{{0, 0, 5}, 1}), -1, 1,
               "inside the sphere the roots have opposite signs; report both, smaller first");
}

// A sphere behind the ray: the line meets it at t = -6 and -4; the ray (t >= 0) does not, and
// that is for the caller to decide from the signs.
TEST(Unit, Task3_SphereBehindTheOriginGivesNegativeRoots) {
    expectHits(intersectRaySphere(Ray{{0, 0, 0}, {0, 0, 1}}, Sphere{{0, 0, -5}, 1}), -6, -4,
               "report where the line meets the sphere, smaller root first, even behind the "
               "origin (the header's contract)");
}

// ---------------------------------------------------------------- Task 07.4: barycentric

namespace {
void expectCoordinates(std::optional<glm::dvec3> got, glm::dvec3 want, const char* why) {
    ASSERT_TRUE(got.has_value()) << "this triangle is not degenerate. " << why;
    EXPECT_NEAR(got->x, want.x, 1e-12) << why;
    EXPECT_NEAR(got->y, want.y, 1e-12) << why;
    EXPECT_NEAR(got->z, want.z, 1e-12) << why;
}
const glm::dvec2 kA(1, 1), kB(5, 2), kC(2, 4);
} // namespace

TEST(Unit, Task4_VerticesHaveUnitCoordinates) {
    const char* why = "at vertex a, (alpha, beta, gamma) = (1, 0, 0), and so on (§7.9.1)";
    expectCoordinates(barycentric(kA, kA, kB, kC), {1, 0, 0}, why);
    expectCoordinates(barycentric(kB, kA, kB, kC), {0, 1, 0}, why);
    expectCoordinates(barycentric(kC, kA, kB, kC), {0, 0, 1}, why);
}

// The centroid (a + b + c) / 3 = (8/3, 7/3) splits the triangle into three of equal area.
TEST(Unit, Task4_CentroidHasOneThirdEach) {
    expectCoordinates(barycentric((kA + kB + kC) / 3.0, kA, kB, kC), glm::dvec3(1.0 / 3),
                      "each coordinate is a sub-triangle's area over the whole (§7.9.1)");
}

// a = (0, 0), b = (4, 0), c = (0, 4). p = (3, 3) is beyond the edge bc: from
// p = alpha a + beta b + gamma c, x: 4 beta = 3, y: 4 gamma = 3, so alpha = 1 - 6/4 = -1/2.
// p = (-1, -1): beta = gamma = -1/4 and alpha = 3/2.
TEST(Unit, Task4_OutsidePointsHaveANegativeCoordinate) {
    const char* why = "outside the triangle a coordinate is negative: use signed areas, not "
                      "unsigned areas (absolute values), for the sub-triangles (§7.9.1)";
    expectCoordinates(barycentric({3, 3}, {0, 0}, {4, 0}, {0, 4}), {-0.5, 0.75, 0.75}, why);
    expectCoordinates(barycentric({-1, -1}, {0, 0}, {4, 0}, {0, 4}), {1.5, -0.25, -0.25}, why);
}

// On the edge bc, alpha is exactly 0: (2, 2) is the middle of bc.
TEST(Unit, Task4_PointsOnAnEdgeHaveAZeroCoordinate) {
    expectCoordinates(barycentric({2, 2}, {0, 0}, {4, 0}, {0, 4}), {0, 0.5, 0.5},
                      "on the edge opposite a, the triangle (p, b, c) has no area (§7.9.1)");
}

// The coordinates are the triangle's, not its orientation's: listing the vertices clockwise
// (a, c, b) gives the same numbers, in the new order.
TEST(Unit, Task4_ClockwiseTrianglesGiveTheSameCoordinates) {
    const glm::dvec2 p(2.5, 2.25);
    const auto ccw = barycentric(p, kA, kB, kC), cw = barycentric(p, kA, kC, kB);
    ASSERT_TRUE(ccw && cw);
    const char* why = "divide each signed sub-area by the signed area of abc, so the signs "
                      "cancel for a clockwise triangle (§7.9.1)";
    EXPECT_NEAR(cw->x, ccw->x, 1e-12) << why;
    EXPECT_NEAR(cw->y, ccw->z, 1e-12) << why;
    EXPECT_NEAR(cw->z, ccw->y, 1e-12) << why;
}

// For any p, inside or out: the coordinates sum to 1 and recombine the vertices into p.
TEST(Unit, Task4_CoordinatesRecombineIntoThePoint) {
    for (glm::dvec2 p : {glm::dvec2(2.5, 2.25), glm::dvec2(-3, 7), glm::dvec2(10, -1)}) {
        const auto abg = barycentric(p, kA, kB, kC);
        ASSERT_TRUE(abg.has_value());
        EXPECT_NEAR(abg->x + abg->y + abg->z, 1.0, 1e-12) << "alpha + beta + gamma = 1 (§7.9.1)";
        const glm::dvec2 q = abg->x * kA + abg->y * kB + abg->z * kC;
        EXPECT_NEAR(glm::distance(p, q), 0.0, 1e-12)
            << "alpha a + beta b + gamma c must be p (§7.9.1)";
    }
}

// ---------------------------------------------------------------- Task 07.5: winding number

TEST(Unit, Task5_SquareWindsOnceAroundItsInside) {
    for (glm::dvec2 p : {glm::dvec2(1, 1), glm::dvec2(3, 2.5), glm::dvec2(0.5, 3.9)})
        EXPECT_EQ(windingNumber(p, kSquare), 1)
            << "a counter-clockwise square winds once around its inside (§7.10.1)";
    for (glm::dvec2 p : {glm::dvec2(5, 2), glm::dvec2(2, 5), glm::dvec2(2, -1)})
        EXPECT_EQ(windingNumber(p, kSquare), 0) << "outside, the winding number is 0 (§7.10.1)";
}

TEST(Unit, Task5_ClockwiseSquareWindsMinusOnce) {
    EXPECT_EQ(windingNumber({2, 2}, reversed(kSquare)), -1)
        << "clockwise turns count -1: an edge going down adds -1 (§7.10.1)";
}

// In the U's notch, at (3, 4), the ray to the right crosses the notch's right side going down
// (-1) and the U's outer right side going up (+1): 0. Left of the U, at (-1, 1), likewise. In
// an arm, at (1, 4): +1 - 1 + 1 = 1.
TEST(Unit, Task5_PointOutsideAConcavePolygonWindsZero) {
    const char* why = "an edge going down must count -1 and one going up +1: counting "
                      "crossings without their sign makes 2 out of 0 (§7.10.1)";
    EXPECT_EQ(windingNumber({3, 4}, kU), 0) << "in the notch: " << why;
    EXPECT_EQ(windingNumber({-1, 1}, kU), 0) << "left of the U: " << why;
    EXPECT_EQ(windingNumber({1, 4}, kU), 1) << "in the left arm: " << why;
    EXPECT_EQ(windingNumber({5, 4}, kU), 1) << "in the right arm";
    EXPECT_EQ(windingNumber({3, 1}, kU), 1) << "in the base, below the notch";
}

// The pentagram {5/2} goes around its centre twice: the winding number is 2 in the central
// pentagon, 1 in each of the five points, 0 outside.
TEST(Unit, Task5_PentagramWindsTwiceAroundItsCentre) {
    const Polygon star = pentagram({0.5, 0.5}, 0.45);
    EXPECT_EQ(windingNumber({0.5, 0.5}, star), 2)
        << "the star turns twice around its centre: add +1 or -1 per crossing (§7.10.2)";
    EXPECT_EQ(windingNumber({0.5, 0.9}, star), 1) << "in the top point (§7.10.2)";
    EXPECT_EQ(windingNumber({0.5, 0.99}, star), 0) << "above the top point";
    EXPECT_EQ(windingNumber({0.1, 0.5}, star), 0) << "left of the star, between two points";
}

// §7.10.2: the centre of the pentagram (winding 2) is outside by the even-odd rule and inside
// by the nonzero rule; a point of the star (winding 1) is inside by both; outside is outside.
TEST(Unit, Task5_EvenOddAndNonzeroDisagreeWhereItWindsTwice) {
    const Polygon star = pentagram({0.5, 0.5}, 0.45);
    EXPECT_FALSE(insidePolygon({0.5, 0.5}, star, FillRule::EvenOdd))
        << "even-odd: winding 2 is even, so outside (§7.10.2)";
    EXPECT_TRUE(insidePolygon({0.5, 0.5}, star, FillRule::Nonzero))
        << "nonzero: winding 2 is not 0, so inside (§7.10.2)";
    EXPECT_TRUE(insidePolygon({0.5, 0.9}, star, FillRule::EvenOdd));
    EXPECT_TRUE(insidePolygon({0.5, 0.9}, star, FillRule::Nonzero));
    EXPECT_FALSE(insidePolygon({0.1, 0.5}, star, FillRule::EvenOdd));
    EXPECT_FALSE(insidePolygon({0.1, 0.5}, star, FillRule::Nonzero));
}

// A clockwise square winds -1 around its inside: odd, and not zero, so inside by both rules.
// (In C++, -1 % 2 is -1, not 1.)
TEST(Unit, Task5_ClockwiseInsideIsInsideByBothRules) {
    const char* why = "winding number -1 is odd and nonzero: test w % 2 != 0, not w % 2 == 1, "
                      "and w != 0, not w > 0 (§7.10.2)";
    EXPECT_TRUE(insidePolygon({2, 2}, reversed(kSquare), FillRule::EvenOdd)) << why;
    EXPECT_TRUE(insidePolygon({2, 2}, reversed(kSquare), FillRule::Nonzero)) << why;
}

// The square traced twice winds twice around its inside: outside by even-odd, inside by nonzero.
TEST(Unit, Task5_SquareTracedTwiceWindsTwice) {
    Polygon twice = kSquare;
    twice.insert(twice.end(), kSquare.begin(), kSquare.end());
    EXPECT_EQ(windingNumber({2, 2}, twice), 2) << "each trip around adds 1 (§7.10.2)";
    EXPECT_FALSE(insidePolygon({2, 2}, twice, FillRule::EvenOdd));
    EXPECT_TRUE(insidePolygon({2, 2}, twice, FillRule::Nonzero));
}

// ---------------------------------------------------------------- Task 07.6: signed area

TEST(Unit, Task6_CounterClockwiseAreaIsPositive) {
    const Polygon rect{{0, 0}, {4, 0}, {4, 3}, {0, 3}};
    EXPECT_DOUBLE_EQ(signedArea(rect), 12.0) << "4 x 3, counter-clockwise: +12 (§7.10.3)";
    EXPECT_DOUBLE_EQ(signedArea(reversed(rect)), -12.0) << "clockwise: -12 (§7.10.3)";
}

// The right triangle with legs 4 and 3 has area 6; the U has 6 x 5 - 2 x 3 = 24.
TEST(Unit, Task6_TriangleAndConcavePolygon) {
    EXPECT_DOUBLE_EQ(signedArea({{0, 0}, {4, 0}, {0, 3}}), 6.0);
    EXPECT_DOUBLE_EQ(signedArea(kU), 24.0)
        << "a concave polygon: the triangles from a fixed point add with their signs (§7.10.3)";
}

// Measured from the centre of a pentagram of circumradius R, each of its 5 edges spans 144
// degrees, so its signed area is 5 * (1/2) R^2 sin(144 deg): the central pentagon, wound
// twice, counts twice, and the five points once.
TEST(Unit, Task6_PentagramCountsItsCentreTwice) {
    const double R = 0.45;
    EXPECT_NEAR(signedArea(pentagram({0.5, 0.5}, R)), 2.5 * R * R * std::sin(0.8 * M_PI), 1e-14)
        << "each region counts as many times as the polygon winds around it (§7.10.3)";
}

TEST(Unit, Task6_FewerThanThreeVerticesEncloseNothing) {
    EXPECT_EQ(signedArea({}), 0.0);
    EXPECT_EQ(signedArea({{1, 2}}), 0.0);
    EXPECT_EQ(signedArea({{1, 2}, {5, -3}}), 0.0) << "a segment there and back has no area";
}

// ---------------------------------------------------------------- Task 07.7: Newell's normal

TEST(Unit, Task7_SquareInTheXYPlaneFacesUpZ) {
    const std::vector<glm::dvec3> ccw{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    EXPECT_EQ(newellNormal(ccw), glm::dvec3(0, 0, 1))
        << "counter-clockwise seen from +z: the normal is +z, its length the area 1 (§7.10.4)";
    EXPECT_EQ(newellNormal({ccw.rbegin(), ccw.rend()}), glm::dvec3(0, 0, -1));
}

// A 3 x 3 square in a tilted plane, spanned by u = (1, 2, 2) and v = (2, 1, -2) (both 3 long,
// perpendicular): its vector area is u x v = (2*(-2) - 2*1, 2*2 - 1*(-2), 1*1 - 2*2) =
// (-6, 6, -3), of length 9. All three components differ from 0, so every sum is checked.
TEST(Unit, Task7_TiltedRectangleHasItsVectorArea) {
    const glm::dvec3 p(1, -2, 0.5), u(1, 2, 2), v(2, 1, -2);
    const glm::dvec3 n = newellNormal({p, p + u, p + u + v, p + v});
    const char* why = "expected u x v = (-6, 6, -3): a component with the wrong sign is a sign "
                      "error in one of Newell's sums; n.x pairs (y_i - y_j) with (z_i + z_j), "
                      "and so on cyclically (§7.10.4)";
    EXPECT_NEAR(n.x, -6.0, 1e-12) << why;
    EXPECT_NEAR(n.y, 6.0, 1e-12) << why;
    EXPECT_NEAR(n.z, -3.0, 1e-12) << why;
}

// The triangle (1,0,0), (0,1,0), (0,0,1) has area sqrt(3)/2 and faces (1,1,1): its vector area
// is (b - a) x (c - a) / 2 = (1, 1, 1) / 2.
TEST(Unit, Task7_LengthIsTheArea) {
    const glm::dvec3 n = newellNormal({{1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
    EXPECT_NEAR(glm::distance(n, glm::dvec3(0.5)), 0.0, 1e-15)
        << "the vector's length is the polygon's area: half of Newell's sums (§7.10.4)";
}

// The U at height z = 7, listed from its reflex corner (4, 2): the cross product of the first
// two edges there points down (-z), but the polygon turns counter-clockwise seen from above.
// Newell's vector: (0, 0, 24), the area.
TEST(Unit, Task7_ConcavePolygonIsNotFlipped) {
    std::vector<glm::dvec3> u;
    for (size_t i = 0; i < kU.size(); ++i) {
        const glm::dvec2 q = kU[(i + 4) % kU.size()]; // start at (4, 2)
        u.push_back({q.x, q.y, 7});
    }
    const glm::dvec3 n = newellNormal(u);
    EXPECT_NEAR(glm::distance(n, glm::dvec3(0, 0, 24)), 0.0, 1e-12)
        << "a normal from the first corner flips at a reflex vertex; sum over all edges "
           "(§7.10.4)";
}

// ---------------------------------------------------------------- Images

namespace {
constexpr int kPictureSize = 200;
constexpr const char* kInsideHint =
    "Compare output.png with reference.png. Bands filled to the left of the star: crossings "
    "counted without their sign (§7.10.1). Centre filled under even-odd, or empty under nonzero: "
    "the rules swapped (§7.10.2).";
} // namespace

TEST(Images, Task5_PentagramEvenOdd) {
    cg::testing::expectMatchesReference(
        "pentagram_evenodd", insideMap(pentagram(), FillRule::EvenOdd, kPictureSize), kInsideHint);
}

TEST(Images, Task5_PentagramNonzero) {
    cg::testing::expectMatchesReference(
        "pentagram_nonzero", insideMap(pentagram(), FillRule::Nonzero, kPictureSize), kInsideHint);
}

// White 0, light blue 1, dark blue 2, black 3 and more, red for negative numbers.
TEST(Images, Task5_PentagramWindingNumbers) {
    cg::testing::expectMatchesReference(
        "pentagram_winding", windingMap(pentagram(), kPictureSize),
        "The centre should be dark blue (2), the points light blue (1), the rest white (0). Red "
        "means the signs are reversed; black or dark blue outside the star means crossings "
        "counted without their sign (§7.10.1).");
}

// Red, green and blue at a, b and c, blending between; white outside.
TEST(Images, Task4_BarycentricTriangle) {
    cg::testing::expectMatchesReference(
        "barycentric", barycentricPicture(PictureTriangle{}, kPictureSize),
        "Colour outside the triangle means no coordinate went negative there: unsigned areas "
        "(§7.9.1). Colours swapped between the corners: the coordinates are in the wrong order "
        "(alpha belongs to a).");
}
