// Lab 04-corner-cutting: extremes (handouts/README.md: coincident and collinear points, 2 points, very
// many steps) and bad input. Each test names the failure it guards against.
#include "support.h"
#include <climits>
#include <limits>

using namespace cornercut;
using namespace cctest;

namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();
} // namespace

// ---------------------------------------------------------------- coincident and collinear

// Guards against: a step that divides by an edge's length (0 for coincident points) and
// returns NaN. Coincident points are a legal polygon: every cut point is that point.
TEST(Extremes, Task1_CoincidentPointsGiveNoNaN) {
    const Points same(5, Point(12.5, -3.25));
    for (bool closed : {true, false}) {
        const Points one = closed ? cutCornersClosed(same) : cutCornersOpen(same);
        expectPoints(one, Points(10, same[0]), "coincident points cut to themselves, no NaN");
        const Points many = cornerCut(same, closed, 6);
        ASSERT_TRUE(finite(many)) << "NaN after 6 steps on coincident points";
        expectPoints(many, Points(5 * 64, same[0]), "coincident points stay put");
    }
}

// Guards against: P + t (Q - P) with Q - P overflowing. Two points 3e308 apart are each
// representable, and so is every weighted sum 3/4 P + 1/4 Q between them.
TEST(Extremes, Task1_HugeCoordinatesDoNotOverflow) {
    const double big = 1.5e308;
    const Points wide = {{-big, -big}, {big, -big}, {big, big}, {-big, big}};
    const Points cut = cutCornersClosed(wide);
    EXPECT_TRUE(finite(cut)) << "overflow at huge coordinates: write the cut points as weighted "
                                "sums 3/4 P + 1/4 Q, not P + 1/4 (Q - P): "
                             << str(cut);
    EXPECT_TRUE(finite(cutCornersOpen(wide))) << "overflow in the open step";
}

// Guards against: rounding that moves collinear points off their line. On y = x both
// coordinates of every cut point are the same weighted sum, so they stay equal exactly; the
// open polygon stays inside its end points.
TEST(Extremes, Task2_CollinearPointsStayOnTheLine) {
    const Points line = {{0, 0}, {1, 1}, {1, 1}, {5, 5}, {6.5, 6.5}};
    for (bool closed : {false, true}) {
        const Points cut = cornerCut(line, closed, 7);
        ASSERT_TRUE(finite(cut));
        for (const Point& p : cut) {
            ASSERT_EQ(p.x, p.y) << "a collinear polygon's cut points must stay on its line";
            ASSERT_GE(p.x, 0.0);
            ASSERT_LE(p.x, 6.5);
        }
    }
}

// 2 points: open, the segment keeps its ends and every cut point lies on it; closed, the two
// edges are the segment there and back, and the four points of a step are the 1/4 and 3/4
// points, twice.
TEST(Extremes, Task2_TwoPoints) {
    const Points two = {{10, 20}, {50, 40}};
    expectPoints(cutCornersOpen(two), {{10, 20}, {20, 25}, {40, 35}, {50, 40}},
                 "2 points, open: P_0, the 1/4 and 3/4 points, P_1");
    expectPoints(cutCornersClosed(two), {{20, 25}, {40, 35}, {40, 35}, {20, 25}},
                 "2 points, closed: the edge there and back");
    const Points cut = cornerCut(two, false, 10);
    ASSERT_EQ(cut.size(), 2u << 10);
    for (const Point& p : cut)
        EXPECT_NEAR(p.y, 20 + (p.x - 10) / 2, 1e-12) << "off the segment at " << str(p);
    // the open curve of 2 points is the segment itself
    EXPECT_LE(glm::distance(limitCurve(two, false, 1), Point(30, 30)), 1e-12);
}

// ---------------------------------------------------------------- very many steps

// Guards against: doubling the points a thousand times (the machine runs out of memory, or the
// count overflows and wraps to a small number): refused at once, saying why.
TEST(Extremes, Task3_VeryManyStepsAreRefusedAtOnce) {
    const Points square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int steps : {21, 64, 1000, INT_MAX})
        expectRefused([&] { cornerCut(square, true, steps); }, "kMaxPoints",
                      std::to_string(steps) +
                          " steps on 4 points: more than kMaxPoints points "
                          "must be refused with cg::InputError before any work");
}

// The cap is exact: 2 points cut 21 times make 2^22 = kMaxPoints points, allowed; 22 steps
// would make twice that.
TEST(Extremes, Task3_TheCapIsExact) {
    const Points two = {{0, 0}, {100, 50}};
    EXPECT_EQ(cornerCut(two, false, 21).size(), kMaxPoints) << "exactly kMaxPoints is allowed";
    expectRefused([&] { cornerCut(two, false, 22); }, "kMaxPoints", "2 x 2^22 points");
}

// No edge to cut: 0 or 1 point comes back unchanged, however many steps (it never grows).
TEST(Extremes, Task3_NoPointsAndOnePoint) {
    EXPECT_TRUE(cornerCut({}, true, 1000).empty());
    expectPoints(cornerCut({{3, 4}}, false, 1000), {{3, 4}}, "one point stays one point");
    expectPoints(cutCornersClosed({{3, 4}}), {{3, 4}}, "one point, closed step");
    expectPoints(cutCornersOpen({}), {}, "no points, open step");
}

// Guards against: losing the piece (or returning NaN) for u far outside [0, n): the closed
// curve repeats, and one point is a curve that stays there.
TEST(Extremes, Task4_FarParametersAndOnePoint) {
    const Points square = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
    for (double u : {1e15, -1e15, 4.0 * (1 << 30) + 0.5, -1e-300}) {
        const Point p = limitCurve(square, true, u);
        EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y)) << "u = " << u;
        EXPECT_TRUE(p.x >= 0 && p.x <= 4 && p.y >= 0 && p.y <= 4)
            << "u = " << u << " gave " << str(p) << ", outside the polygon's hull";
    }
    EXPECT_LE(glm::distance(limitCurve(square, true, 4.0 * (1 << 30) + 0.5), Point(3.5, 0.5)), 1e-9)
        << "u = 4 2^30 + 1/2 is u = 1/2 again";
    EXPECT_EQ(limitCurve({{7, 8}}, true, 0.3), Point(7, 8));
    EXPECT_EQ(limitCurve({{7, 8}}, false, 1.0), Point(7, 8));
}

// ---------------------------------------------------------------- bad input

TEST(BadInput, Task3_NegativeStepsAreRefused) {
    expectRefused([] { cornerCut({{0, 0}, {1, 1}}, true, -1); }, "steps", "-1 steps");
}

TEST(BadInput, Task4_LimitCurveRefusesWhatHasNoCurve) {
    const Points elbow = {{0, 0}, {8, 0}, {8, 8}};
    expectRefused([] { limitCurve({}, true, 0); }, "no points", "an empty polygon has no curve");
    expectRefused([&] { limitCurve(elbow, true, kNaN); }, "finite", "u = NaN");
    expectRefused([&] { limitCurve(elbow, true, kInf); }, "finite", "u = infinity");
    expectRefused([&] { limitCurve(elbow, false, -0.5); }, "outside", "open, u < 0");
    expectRefused([&] { limitCurve(elbow, false, 3.5); }, "outside", "open, u > n");
}

// The driver stops with one line and exit 1, naming the file and line, on a bad points file,
// and before opening anything on too many steps. (The starter stops earlier: not implemented.)
TEST(BadInput, Task3_TheDriverRefusesBadFilesAndTooManySteps) {
    const std::filesystem::path dir = cg::testing::artifactDir();
    const std::string bad = (dir / "bad_points.txt").string();
    std::ofstream(bad) << "# two good points, then a bad line\n10 10\n20 30\n40 fifty\n";
    std::string err;
    int rc = runLabDriver("--out " + dir.string() + " --points " + bad, err);
    ASSERT_EQ(err.find("not implemented: "), std::string::npos) << err;
    EXPECT_EQ(rc, 1) << err;
    EXPECT_NE(err.find("bad_points.txt:4:"), std::string::npos) << "want file:line; got " << err;
    rc = runLabDriver("--out " + dir.string() + " --steps 40", err);
    EXPECT_EQ(rc, 1) << err;
    EXPECT_NE(err.find("kMaxPoints"), std::string::npos) << err;
    EXPECT_FALSE(std::filesystem::exists(dir / "corner_cutting.png"))
        << "nothing is written on bad input";
}
