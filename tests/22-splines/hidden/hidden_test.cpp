// Hidden variants of lab 22-splines (instructor only: left out of the student release). Other
// polygons, degrees and step counts than the visible tests use, so a submission that
// special-cases the visible cases loses these points.
#include "../support.h"

using namespace splines;
using namespace sptest;

namespace {
// A heptagon, clockwise, off the grid; and an open zigzag with one short edge.
const Points kHeptagon = {{80.5, 108.25}, {122.75, 90}, {138, 48.5}, {110, 14},
                          {58.25, 16},    {24, 46.125}, {36.5, 92}};
const Points kZigzag = {{12, 20}, {30, 100}, {52, 24},   {78, 96},
                        {83, 97}, {100, 30}, {124, 104}, {148, 18}};
} // namespace

TEST(Hidden, Task2_OtherDegrees) {
    for (std::size_t n : {2u, 5u, 8u}) {
        const Points p(kZigzag.begin(), kZigzag.begin() + std::ptrdiff_t(n));
        for (double t : {0.0, 0.15, 0.5, 0.66, 1.0})
            EXPECT_TRUE(near(deCasteljau(p, t), bezierRecursive(p, t)))
                << "a hidden variant: degree " << n - 1 << ", t = " << t;
    }
}

TEST(Hidden, Task6_OtherPolygons) {
    for (double alpha : {0.5, 1.0, 0.3})
        for (bool closed : {true, false}) {
            const Points& p = closed ? kHeptagon : kZigzag;
            for (std::size_t i = 0; i < segmentCount(p.size(), closed); ++i)
                for (double t : {0.0, 0.2, 0.5, 0.8, 1.0})
                    EXPECT_TRUE(
                        near(catmullRom(p, closed, alpha, i, t), barryGoldman(p, alpha, i, t)))
                        << "a hidden variant: alpha = " << alpha << (closed ? ", closed" : ", open")
                        << ", segment " << i << ", t = " << t;
        }
}

TEST(Hidden, Task6_ZigzagPicture) {
    cg::testing::expectMatchesReferenceIn(
        CG_LAB_HIDDEN_REF_DIR, "zigzag", picture(kZigzag, Curve::Parameterizations, false),
        "a hidden variant: another polyline, its short edge looping in the uniform spline only",
        cg::testing::labThresholds());
}

TEST(Hidden, Task7_OtherPolygons) {
    for (bool closed : {true, false}) {
        const Points& p = closed ? kHeptagon : kZigzag;
        for (std::size_t i = 0; i < segmentCount(p.size(), closed); ++i)
            for (double t : {0.0, 0.3, 0.5, 1.0})
                EXPECT_TRUE(near(bspline(p, closed, i, t), bsplineAsCubic(p, i, t)))
                    << "a hidden variant: " << (closed ? "closed" : "open") << ", segment " << i;
        const JointJumps j =
            jointJumps([&](std::size_t i, double t) { return bspline(p, closed, i, t); },
                       segmentCount(p.size(), closed), closed);
        EXPECT_LE(j.acceleration, 1e-8) << "a hidden variant: C2 at every joint";
    }
}

TEST(Hidden, Task8_OtherCounts) {
    for (int steps : {1, 4, 7}) {
        Points want = kHeptagon;
        for (int k = 0; k < steps; ++k)
            want = oracleStep(want, true);
        expectPoints(subdivide(kHeptagon, true, steps), want,
                     "a hidden variant: " + std::to_string(steps) + " closed steps");
    }
    EXPECT_EQ(subdivide(kZigzag, false, 17).size(), (std::size_t(5) << 17) + 3)
        << "8 open points: 2n - 3 a step, 5 x 2^k + 3 after k";
    expectRefused([] { subdivide(kZigzag, false, 18); }, "kMaxPoints", "5 x 2^18 + 3 > 2^20");
    expectRefused([] { subdivide(kHeptagon, true, 18); }, "kMaxPoints", "7 x 2^18 > 2^20");
}
