// Lab 07-geometry at the edges of its domain (handouts/README.md: near-parallel lines, ray-sphere far from
// the origin, degenerate triangles, points on edges). Each test names the failure it guards
// against. Expected values are worked out by hand or computed independently in long double.
#include "geometry.h"
#include "geometry_testing.h"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <string>

using namespace geometry;
using namespace geometry::testing;

// ---------------------------------------------------------------- Task 07.1: lines

// Guards against: an absolute tolerance on the cross product calling lines parallel. Each pair
// is at a small but real angle: y = 0 against a line through (0, 1) descending by sin(angle)
// per unit. They meet at x = 1 / slope, worked out in long double from the same doubles. The
// last pair is the second one with both directions scaled by 1e-9: the cross product is then
// 1e-30, yet the lines are the same.
TEST(Extremes, Task1_NearlyParallelLinesStillMeet) {
    struct Case {
        glm::dvec2 d, e;
    };
    const Case cases[] = {{{1, 0}, {1, -1e-9}}, {{1, 0}, {1, -1e-12}}, {{1e-9, 0}, {1e-9, -1e-21}}};
    for (const Case& c : cases) {
        const LineIntersection r = intersectLines(Line2{{0, 0}, c.d}, Line2{{0, 1}, c.e});
        // y: 1 + t e.y = 0, so t = -1 / e.y; x = t e.x; s = x / d.x.
        const long double t = -1.0L / c.e.y, x = t * c.e.x;
        ASSERT_EQ(r.relation, LineRelation::Meet)
            << "lines at an angle of " << -c.e.y / c.e.x << " were not found to meet (they do, "
            << double(x) << " away): an absolute tolerance on cross(d, e) calls them parallel; "
            << "compare |cross(d, e)| with kParallelSine * |d| * |e| instead (§7.7)";
        EXPECT_NEAR(r.point.x / double(x), 1.0, 1e-14) << "the meeting point far away";
        EXPECT_NEAR(r.point.y, 0.0, 1e-14 * double(x));
        EXPECT_NEAR(r.t / double(t), 1.0, 1e-14);
    }
}

// Guards against: the same for the implicit form. y = 0 and 1e-12 x + y = 1 meet at x = 1e12.
TEST(Extremes, Task1_ImplicitNearlyParallelLinesStillMeet) {
    const auto p = intersectLines(ImplicitLine2{{0, 1}, 0}, ImplicitLine2{{1e-12, 1}, 1});
    ASSERT_TRUE(p.has_value()) << "normals at an angle of 1e-12 are not parallel: use the "
                                  "relative test with kParallelSine, not an absolute one (§7.7)";
    EXPECT_NEAR(p->x / (1.0L / 1e-12L), 1.0, 1e-14);
    EXPECT_NEAR(p->y, 0.0, 1e-3);
}

// Guards against: an exact test cross(d, e) == 0. (0.1, 0.7) and (0.3, 2.1) are parallel in
// decimal, but rounded to double their cross product is 2.8e-17, not 0, and the lines would
// "meet" some 1e16 away. With the relative test (sine 1.9e-17 < kParallelSine) they are
// parallel; through (0.2, 1.4), on the first line, they are the same line.
TEST(Extremes, Task1_ParallelAfterRoundingIsParallel) {
    const glm::dvec2 d(0.1, 0.7), e(0.3, 2.1);
    ASSERT_NE(d.x * e.y - d.y * e.x, 0.0) << "test set-up: this pair should round unequally";
    const char* why = "|cross(d, e)| is below its own rounding error here: test it against "
                      "kParallelSine * |d| * |e|, not against exactly 0 (§7.7)";
    EXPECT_EQ(intersectLines(Line2{{0, 0}, d}, Line2{{1, 0}, e}).relation, LineRelation::Parallel)
        << why;
    EXPECT_EQ(intersectLines(Line2{{0, 0}, d}, Line2{{0.2, 1.4}, e}).relation,
              LineRelation::Coincident)
        << why;
    EXPECT_FALSE(intersectLines(implicitForm({{0, 0}, d}), implicitForm({{1, 0}, e}))) << why;
}

// ---------------------------------------------------------------- Task 07.2: ray-plane

// Guards against: returning infinity. Parallel to the plane z = 2 from below, dot(n, Q - P) / 0
// is +inf, which passes a test t >= 0.
TEST(Extremes, Task2_ParallelRayIsNoHitNotInfinity) {
    for (double z : {1.0, 3.0}) {
        const auto t = intersectRayPlane(Ray{{0, 0, z}, {1, 1, 0}}, Plane{{0, 0, 2}, {0, 0, 1}});
        EXPECT_FALSE(t.has_value())
            << "from z = " << z << " parallel to the plane z = 2 gave t = " << (t ? *t : 0.0)
            << ": check dot(n, d) == 0 before dividing "
            << "(§7.8.1)";
    }
}

// Guards against: returning NaN. A ray lying in the plane makes 0 / 0.
TEST(Extremes, Task2_RayInThePlaneIsNoHitNotNaN) {
    const auto t = intersectRayPlane(Ray{{3, 1, 2}, {1, -2, 0}}, Plane{{0, 0, 2}, {0, 0, 1}});
    EXPECT_FALSE(t.has_value()) << "a ray in the plane meets it everywhere, not at one t: no hit "
                                   "(the header's contract), and never NaN";
}

// Guards against: an epsilon on dot(n, d). Rising 1e-12 per unit towards z = 1, the ray meets
// it at t = 1e12; rising 1e-300, at 1e300, still a double. Rising 1e-310 (a subnormal), t would
// be 1e310, beyond any double: no hit rather than infinity.
TEST(Extremes, Task2_GrazingRayMeetsThePlaneFarAway) {
    const Plane plane{{0, 0, 1}, {0, 0, 1}};
    for (double rise : {1e-12, 1e-300}) {
        const auto t = intersectRayPlane(Ray{{0, 0, 0}, {1, 0, rise}}, plane);
        ASSERT_TRUE(t.has_value()) << "a ray rising " << rise << " per unit does meet the plane: "
                                   << "only dot(n, d) == 0 is parallel (§7.8.1)";
        EXPECT_NEAR(*t * rise, 1.0, 1e-15);
    }
    const auto far = intersectRayPlane(Ray{{0, 0, 0}, {1, 0, 1e-310}}, plane);
    EXPECT_FALSE(far.has_value()) << "t = 1e310 is not a finite double: no hit, not infinity";
}

// ---------------------------------------------------------------- Task 07.3: ray-sphere

namespace {

// Shoots rays at a sphere that all hit it (aimed within 0.8 radii of the centre) and checks
// each crossing against the long-double reference: within kUlps units in the last place of t,
// in T. Returns a failure message with the measured worst error, or "" when all pass.
constexpr double kUlps = 8;

template <typename T> std::string checkFarSphere(double radius, double distance) {
    const auto shots = shotsAtSphere<T>(radius, distance, 0.0, 0.8, 48);
    int kept = 0, missed = 0;
    long double worstUlps = 0, worstRadii = 0;
    for (const Shot<T>& s : shots) {
        if (!(s.ref.hit && s.ref.impact <= 0.9L)) continue; // rounding moved the aim too far
        ++kept;
        const SphereHits<T> h = intersectRaySphere(s.ray, s.sphere);
        if (!h.hit || !std::isfinite(double(h.tNear)) || !std::isfinite(double(h.tFar))) {
            ++missed;
            continue;
        }
        const long double err =
            std::max(std::fabs(h.tNear - s.ref.tNear), std::fabs(h.tFar - s.ref.tFar));
        worstUlps = std::max(worstUlps, err / ulpOf<T>(s.ref.tFar));
        worstRadii = std::max(worstRadii, err / radius);
    }
    if (kept < 40) return "test set-up: only " + std::to_string(kept) + " rays kept";
    // The figures, for the handout's table: --gtest_output=json lists them with the test.
    char figure[32];
    std::snprintf(figure, sizeof figure, "%.3Lg", worstUlps);
    ::testing::Test::RecordProperty("worst_error_ulps", figure);
    std::snprintf(figure, sizeof figure, "%.3Lg", worstRadii);
    ::testing::Test::RecordProperty("worst_error_radii", figure);
    ::testing::Test::RecordProperty("rays", kept);
    ::testing::Test::RecordProperty("missed", missed);
    if (missed == 0 && worstUlps <= kUlps) return "";
    char msg[600];
    std::snprintf(msg, sizeof msg,
                  "a sphere of radius %g at distance %g in %s: %d of %d rays that hit were called "
                  "misses, and the worst crossing is %.3Lg ulps of t (%.3Lg radii) from the "
                  "reference (limit %g ulps). This is catastrophic cancellation in b^2 - 4ac: both "
                  "are about D^2 and their difference about r^2. Compute the discriminant from "
                  "the offset f between the centre and the line's nearest point, r^2 - |f|^2, "
                  "and the roots as q = -(b + sign(b) sqrt(disc)), c / q and q / a (§7.8.2; "
                  "handout, Task 07.3)",
                  radius, distance, sizeof(T) == 4 ? "float" : "double", missed, kept, worstUlps,
                  worstRadii, kUlps);
    return msg;
}

} // namespace

// Guards against: catastrophic cancellation in the textbook quadratic. A sphere of radius 1e-3
// 1e3 away (D/r = 1e6): in float, b^2 and 4ac agree in every digit float has.
TEST(Extremes, Task3_SmallSphereFarAwayInFloat) {
    const std::string failure = checkFarSphere<float>(1e-3, 1e3);
    EXPECT_TRUE(failure.empty()) << failure;
}

// Guards against: the same in double, where the textbook formula keeps about 4 of 16 digits.
TEST(Extremes, Task3_SmallSphereFarAwayInDouble) {
    const std::string failure = checkFarSphere<double>(1e-3, 1e3);
    EXPECT_TRUE(failure.empty()) << failure;
}

// Guards against: catastrophic cancellation for a unit sphere 1e4 away (D/r = 1e4), in float.
TEST(Extremes, Task3_UnitSphereTenThousandAwayInFloat) {
    const std::string failure = checkFarSphere<float>(1.0, 1e4);
    EXPECT_TRUE(failure.empty()) << failure;
}

// Guards against: the same in double, where the textbook formula keeps about 8 of 16 digits.
TEST(Extremes, Task3_UnitSphereTenThousandAwayInDouble) {
    const std::string failure = checkFarSphere<double>(1.0, 1e4);
    EXPECT_TRUE(failure.empty()) << failure;
}

// Guards against: false hits from a garbage discriminant. Rays aimed 1.6 to 2.5 radii from the
// centre of the far small sphere pass beside it; the reference confirms each passes at least
// 1.5 radii away (in float, one ulp of the distance 1e3 is already 0.06 radii).
TEST(Extremes, Task3_RaysBesideAFarSphereMiss) {
    const auto shots = shotsAtSphere<float>(1e-3, 1e3, 1.6, 2.5, 48);
    int kept = 0, falseHits = 0;
    for (const Shot<float>& s : shots) {
        if (s.ref.hit || s.ref.impact < 1.5L) continue;
        ++kept;
        falseHits += intersectRaySphere(s.ray, s.sphere).hit;
    }
    ASSERT_GE(kept, 40) << "test set-up";
    ::testing::Test::RecordProperty("rays", kept);
    ::testing::Test::RecordProperty("false_hits", falseHits);
    EXPECT_EQ(falseHits, 0) << falseHits << " of " << kept << " rays that pass at least 1.5 radii "
                            << "from the centre were called hits: the discriminant b^2 - 4ac "
                            << "lost its digits to cancellation; use r^2 - |f|^2 (§7.8.2)";
}

// ---------------------------------------------------------------- Task 07.4: barycentric

// Guards against: NaN or infinity from dividing by a zero area. Collinear vertices, repeated
// vertices, one point three times, and (0, 0), (0.1, 0.7), (0.3, 2.1), collinear in decimal
// but not after rounding (twice its area is 2.8e-17, far below 1e-12 of its longest edge
// squared, 4.5).
TEST(Extremes, Task4_DegenerateTrianglesHaveNoCoordinates) {
    const glm::dvec2 tris[][3] = {{{0, 0}, {1, 1}, {3, 3}},
                                  {{2, 1}, {2, 1}, {5, 7}},
                                  {{4, 4}, {4, 4}, {4, 4}},
                                  {{0, 0}, {0.1, 0.7}, {0.3, 2.1}}};
    for (const auto& t : tris) {
        const auto abg = barycentric({0.5, 0.5}, t[0], t[1], t[2]);
        EXPECT_FALSE(abg.has_value())
            << "a triangle with no area has no barycentric coordinates: return nullopt when "
               "twice its area is at most kDegenerateTriangle * (longest edge)^2 (§7.9.1); got ("
            << (abg ? abg->x : 0) << ", " << (abg ? abg->y : 0) << ", " << (abg ? abg->z : 0)
            << ") for vertices (" << t[0].x << ", " << t[0].y << "), (" << t[1].x << ", " << t[1].y
            << "), (" << t[2].x << ", " << t[2].y << ")";
    }
}

// Guards against: an absolute tolerance on the area. A well-shaped triangle 1e-100 across
// (area 1e-200) is not degenerate: its centroid has coordinates 1/3 each.
TEST(Extremes, Task4_TinyTriangleIsNotDegenerate) {
    const glm::dvec2 a(1e-100, 0), b(3e-100, 1e-100), c(1e-100, 2e-100);
    const auto abg = barycentric((a + b + c) / 3.0, a, b, c);
    ASSERT_TRUE(abg.has_value()) << "degenerate means flat for its size, not small: compare the "
                                    "area with the longest edge squared (kDegenerateTriangle)";
    EXPECT_NEAR(abg->x, 1.0 / 3, 1e-12);
    EXPECT_NEAR(abg->y, 1.0 / 3, 1e-12);
    EXPECT_NEAR(abg->z, 1.0 / 3, 1e-12);
}

// Guards against: a tolerance so loose that thin triangles lose their coordinates. (0, 0),
// (1, 0), (0.5, 1e-9) is 1e-9 tall for 1 long, a thousand times above the limit. p = (0.5,
// 0.5e-9): gamma = p.y / c.y = 1/2; from x, beta + gamma / 2 = 1/2, so beta = 1/4, alpha = 1/4.
TEST(Extremes, Task4_ThinTriangleStillHasCoordinates) {
    const glm::dvec2 c(0.5, 1e-9);
    const auto abg = barycentric({0.5, 0.5 * c.y}, {0, 0}, {1, 0}, c);
    ASSERT_TRUE(abg.has_value()) << "height / length = 1e-9 is thin, not degenerate (limit 1e-12)";
    EXPECT_NEAR(abg->x, 0.25, 1e-12);
    EXPECT_NEAR(abg->y, 0.25, 1e-12);
    EXPECT_NEAR(abg->z, 0.5, 1e-12);
}

// Guards against: areas from absolute coordinates far from the origin (products of 1e8 by 1e8
// cancel). a = (1e8, 1e8), b = a + (4, 0), c = a + (0, 4), p = a + (1, 2): from
// p - a = beta (4, 0) + gamma (0, 4), beta = 1/4, gamma = 1/2, alpha = 1/4. Every input is
// exact in double.
TEST(Extremes, Task4_TriangleFarFromTheOriginKeepsItsDigits) {
    const glm::dvec2 a(1e8, 1e8), b = a + glm::dvec2(4, 0), c = a + glm::dvec2(0, 4);
    const auto abg = barycentric(a + glm::dvec2(1, 2), a, b, c);
    ASSERT_TRUE(abg.has_value());
    const char* why = "compute the areas from differences of points (b - a, p - a), not from "
                      "products of coordinates near 1e8 (§7.9.1)";
    EXPECT_NEAR(abg->x, 0.25, 1e-12) << why;
    EXPECT_NEAR(abg->y, 0.25, 1e-12) << why;
    EXPECT_NEAR(abg->z, 0.5, 1e-12) << why;
}

// ---------------------------------------------------------------- Task 07.5: points on edges

// Guards against: an undefined answer on the boundary. With the header's rule the square
// [0, 4]^2 contains exactly [0, 4) x [0, 4): its left and bottom edges and its lower left
// corner, but not its right or top edges nor its other corners, whichever way it turns
// (clockwise it winds -1 where it contains).
TEST(Extremes, Task5_PointsOnEdgesFollowTheHalfOpenRule) {
    const Polygon ccw{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, cw{{0, 0}, {0, 4}, {4, 4}, {4, 0}};
    struct Probe {
        glm::dvec2 p;
        bool in;
        const char* where;
    };
    const Probe probes[] = {{{0, 2}, true, "left edge"},     {{2, 0}, true, "bottom edge"},
                            {{4, 2}, false, "right edge"},   {{2, 4}, false, "top edge"},
                            {{0, 0}, true, "lower left"},    {{4, 0}, false, "lower right"},
                            {{4, 4}, false, "upper right"},  {{0, 4}, false, "upper left"},
                            {{2, 2}, true, "middle (check)"}};
    for (const Probe& pr : probes) {
        const char* why = "an edge counts when lower.y <= p.y < upper.y and p is strictly left "
                          "of the edge from its lower end to its upper end (geometry.h, §7.10.1)";
        EXPECT_EQ(windingNumber(pr.p, ccw), pr.in ? 1 : 0)
            << "counter-clockwise, " << pr.where << ": " << why;
        EXPECT_EQ(windingNumber(pr.p, cw), pr.in ? -1 : 0)
            << "clockwise, " << pr.where << ": " << why;
    }
}

// Guards against: counting a vertex on the ray twice, or a horizontal edge at all. In the
// diamond (0, -2), (2, 0), (0, 2), (-2, 0), the ray from (0, 0) runs through the vertex
// (2, 0), where two edges meet: one crossing, w = 1. From (-3, 0) it runs through both side
// vertices: w = 0. In the L (0, 0), (4, 0), (4, 2), (2, 2), (2, 4), (0, 4), the ray from (1, 2)
// runs along the horizontal edge (4, 2)-(2, 2): w = 1; (3, 2) is on that top edge: outside.
TEST(Extremes, Task5_RaysThroughVerticesAndAlongEdges) {
    const Polygon diamond{{0, -2}, {2, 0}, {0, 2}, {-2, 0}};
    const Polygon ell{{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}};
    const char* why = "each edge spans the half-open range lower.y <= p.y < upper.y, so a vertex "
                      "on the ray belongs to exactly one of its edges, and horizontal edges none "
                      "(§7.10.1)";
    EXPECT_EQ(windingNumber({0, 0}, diamond), 1) << why;
    EXPECT_EQ(windingNumber({-3, 0}, diamond), 0) << why;
    EXPECT_EQ(windingNumber({3, 0}, diamond), 0) << why;
    EXPECT_EQ(windingNumber({1, 2}, ell), 1) << why;
    EXPECT_EQ(windingNumber({3, 2}, ell), 0) << why;
    EXPECT_EQ(windingNumber({1, 3}, ell), 1) << why;
}

// Guards against: cracks and double coverage where polygons share an edge. Seven triangles
// fan around (0.3, 0.2) inside a heptagon with irregular, inexact corners; points on the
// shared edges are made by rounding (1 - f) centre + f corner, so they fall a hair either side
// of the exact edge. Each such point must be inside exactly one triangle (the winding numbers
// of the seven add up to 1), and so must the shared centre and the points around it.
TEST(Extremes, Task5_SharedEdgesAreCoveredExactlyOnce) {
    const glm::dvec2 centre(0.3, 0.2);
    const double angles[] = {0.1, 0.9, 1.7, 2.9, 3.6, 4.4, 5.5};
    std::vector<glm::dvec2> corner;
    for (double a : angles)
        corner.push_back({std::cos(a), std::sin(a)});
    std::vector<Polygon> fan;
    for (size_t k = 0; k < corner.size(); ++k)
        fan.push_back({centre, corner[k], corner[(k + 1) % corner.size()]});
    std::vector<glm::dvec2> probes{centre};
    for (const glm::dvec2& c : corner)
        for (double f : {1e-9, 0.1, 0.25, 1.0 / 3, 0.5, 0.7, 0.9, 0.999999})
            probes.push_back((1 - f) * centre + f * c);
    for (double dx : {-1e-17, 0.0, 1e-17})
        for (double dy : {-1e-17, 0.0, 1e-17})
            probes.push_back(centre + glm::dvec2(dx, dy));
    int bad = 0;
    std::string first;
    for (const glm::dvec2& p : probes) {
        int total = 0;
        for (const Polygon& t : fan)
            total += windingNumber(p, t);
        if (total != 1 && bad++ == 0) {
            char s[160];
            std::snprintf(s, sizeof s, "(%.17g, %.17g) is in %d triangles", p.x, p.y, total);
            first = s;
        }
    }
    EXPECT_EQ(bad, 0) << bad << " of " << probes.size() << " points on shared edges are not "
                      << "inside exactly one triangle; the first: " << first << ". Compute p's "
                      << "side of an edge from its lower end to its upper end, as geometry.h "
                      << "says, so that both triangles sharing the edge compute the same number";
}

// Guards against: crashes and garbage on degenerate polygons (no vertices, one, two, all on
// one line, one vertex repeated): they enclose nothing.
TEST(Extremes, Task5_DegeneratePolygonsEncloseNothing) {
    const Polygon polys[] = {
        {}, {{1, 1}}, {{0, 0}, {2, 2}}, {{0, 0}, {1, 1}, {2, 2}}, {{1, 1}, {1, 1}, {1, 1}, {1, 1}}};
    for (const Polygon& poly : polys)
        for (glm::dvec2 p : {glm::dvec2(1, 1), glm::dvec2(0.5, 0.7), glm::dvec2(-1, 1)}) {
            EXPECT_EQ(windingNumber(p, poly), 0) << poly.size() << " vertices";
            EXPECT_FALSE(insidePolygon(p, poly, FillRule::Nonzero)) << poly.size() << " vertices";
        }
}

// ---------------------------------------------------------------- Task 07.6: signed area

// Guards against: the shoelace formula about the origin far from it. For the unit square at
// (1e8, 1e8) its terms x_i y_j - x_j y_i are differences of products near 1e16, where doubles
// are 2 apart, and the area 1 is lost. Measured from a vertex, the products are the square's
// own size. Every coordinate here is exact in double. The triangle's area, by hand: legs 0.5
// and 0.25 from its right angle at (-3e7 + 0.5, 5e7 + 0.25): 0.0625.
TEST(Extremes, Task6_AreaFarFromTheOriginKeepsItsDigits) {
    const double x = 1e8, y = 1e8;
    const Polygon square{{x, y}, {x + 1, y}, {x + 1, y + 1}, {x, y + 1}};
    const char* why = "far from the origin the shoelace formula's products cancel: sum the "
                      "triangles (q, P_i, P_i+1) with q a vertex of the polygon, not the origin "
                      "(§7.10.3)";
    EXPECT_NEAR(signedArea(square), 1.0, 1e-9) << why;
    const glm::dvec2 r(-3e7 + 0.5, 5e7 + 0.25);
    EXPECT_NEAR(signedArea({r, r + glm::dvec2(0.5, 0), r + glm::dvec2(0, 0.25)}), 0.0625, 1e-9)
        << why;
}

// ---------------------------------------------------------------- Task 07.7: Newell's normal

// Guards against: the normal from the first three vertices, which are collinear here (a square
// with an extra vertex in the middle of its first edge): their cross product is 0.
TEST(Extremes, Task7_CollinearFirstVerticesStillGiveTheNormal) {
    const glm::dvec3 n = newellNormal({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}});
    EXPECT_NEAR(glm::distance(n, glm::dvec3(0, 0, 4)), 0.0, 1e-15)
        << "the first three vertices are collinear: use Newell's sums over all edges (§7.10.4)";
}

// Guards against: taking one corner's normal for a polygon that is not quite flat. The saddle
// (0,0,h), (1,0,-h), (1,1,h), (0,1,-h) with h = 0.1: Newell's sums, edge by edge, give
// n.x = 0, n.y = 2h - 4h + 2h + 0 = 0, n.z = 0 + 0 + 2 + 0: the vector area (0, 0, 1) of its
// shadow on the average plane z = 0. The first corner's cross product tilts by 0.28 radians.
TEST(Extremes, Task7_NonPlanarPolygonGetsItsAverageNormal) {
    const double h = 0.1;
    const glm::dvec3 n = newellNormal({{0, 0, h}, {1, 0, -h}, {1, 1, h}, {0, 1, -h}});
    EXPECT_NEAR(glm::distance(n, glm::dvec3(0, 0, 1)), 0.0, 1e-15)
        << "Newell's method averages over every edge; one corner's cross product does not "
           "(§7.10.4)";
}

// Guards against: NaN from normalizing nothing. No vertices, one, two, or all on one line have
// no area: the zero vector.
TEST(Extremes, Task7_DegeneratePolygonsHaveNoArea) {
    const std::vector<glm::dvec3> polys[] = {
        {}, {{1, 2, 3}}, {{1, 2, 3}, {4, 5, 6}}, {{0, 0, 0}, {1, 1, 1}, {3, 3, 3}}};
    for (const auto& poly : polys)
        EXPECT_EQ(newellNormal(poly), glm::dvec3(0.0))
            << poly.size() << " vertices: no area, so the zero vector (do not normalize it)";
}
