// Lab 02-clock-scene at the edges of its domain (handouts/README.md: hands at 0 and 2*pi, tiny and huge
// canvas scales, clipping to the canvas bounds). Each test names the failure it guards against.
#include "support.h"

using namespace clock2d;
using clocktest::expectedTip;
using clocktest::shapeAt;

// Guards against a full turn reported as 360 (or 720) instead of 0: the angles are in [0, 360).
TEST(Extremes, Task1_HandsAtZeroAndFullTurn) {
    const double times[][2] = {{0, 0}, {12, 0}, {24, 0}, {11, 60}, {23, 60}};
    for (const auto& t : times) {
        const HandAngles a = handAngles(t[0], t[1]);
        EXPECT_EQ(a.hourDegrees, 0.0) << t[0] << ":" << t[1]
                                      << ": a whole turn of the hour hand "
                                         "is 0 degrees, the range is [0, 360)";
        EXPECT_EQ(a.minuteDegrees, 0.0) << t[0] << ":" << t[1] << ": 60 minutes is 0 degrees";
    }
}

// Guards against angles that pass 360 (or jump) just before midnight.
TEST(Extremes, Task1_JustBeforeMidnight) {
    const HandAngles a = handAngles(23, 59.999999);
    EXPECT_LT(a.hourDegrees, 360.0);
    EXPECT_GT(a.hourDegrees, 359.999);
    EXPECT_LT(a.minuteDegrees, 360.0);
    EXPECT_GT(a.minuteDegrees, 359.999);
}

// Guards against nonsense times turned into angles silently (25:00, negative, NaN).
TEST(Extremes, Task1_RejectsTimesOffTheClock) {
    const double bad[][2] = {{25, 0}, {-1, 0}, {3, 61}, {3, -0.5}, {NAN, 0}, {1, INFINITY}};
    for (const auto& t : bad)
        clocktest::expectRefused([&] { handAngles(t[0], t[1]); },
                                 "hours in [0, 24] and minutes in [0, 60] (or not finite)");
}

// Guards against the traversal keeping only one level of parent transform, or overflowing
// the stack: a chain of 2000 nodes, each moved 1 to the right and turned 0.18 degrees, puts
// the leaf's origin exactly where the sum of the moves says.
TEST(Extremes, Task3_DeepChainComposesEveryLevel) {
    const int depth = 2000;
    auto leaf = std::make_shared<Node>();
    leaf->name = "n";
    leaf->transform = translation({1, 0});
    leaf->shapes.push_back({{{0, 0}}, glm::vec3(0)});
    std::shared_ptr<Node> top = leaf;
    for (int i = 1; i < depth; ++i) {
        auto n = std::make_shared<Node>();
        n->name = "n";
        n->transform = translation({1, 0}) * rotation(0.18);
        n->children.push_back(top);
        top = n;
    }
    const auto shapes = flatten(*top);
    ASSERT_EQ(shapes.size(), 1u);
    // Node k (from the root, k = 0..1999) turns by 0.18 k degrees before its move: the moves add
    // up to the sum of the unit vectors at 0.18 k degrees, k = 0..1999 (k = 1999 is the leaf).
    Vec2 expected(0);
    for (int k = 0; k < depth; ++k) {
        const double a = 0.18 * k * M_PI / 180;
        expected += Vec2(std::cos(a), std::sin(a));
    }
    EXPECT_NEAR(glm::distance(shapes[0].points[0], expected), 0.0, 1e-9)
        << "every level's transform composes into the leaf's (§2.4.5-2.4.6)";
}

// Guards against clipping done by the traversal (or not at all): a clock centred on the page's
// corner keeps its whole geometry in world coordinates (Images.Task3_ClippedAtTheCorner
// checks the clipped picture).
TEST(Extremes, Task3_ClippedAtCanvasBounds) {
    ClockLayout layout;
    layout.centre = {0, 120}; // the page's bottom left corner
    ClockScene c = makeClock(layout);
    setTime(c, 1, 45);
    double minX = 1e9;
    for (const auto& s : flatten(*c.root))
        for (Vec2 p : s.points)
            minX = std::min(minX, p.x);
    EXPECT_NEAR(minX, -25, 1e-9) << "the rim's leftmost point, off the page: do not clip in "
                                    "the traversal; the canvas clips";
}

// Guards against losing the hands on a tiny canvas scale (1e-6 mm a unit: the clock is 100 nm
// across): world positions stay exact relative to the clock's size.
TEST(Extremes, Task4_TinyCanvasScale) {
    ClockLayout layout;
    layout.mmPerUnit = 1e-6;
    layout.centre = {3e7, 3e7}; // the page's centre, (30, 30) mm
    ClockScene c = makeClock(layout);
    setTime(c, 1, 45);
    const auto shapes = flatten(*c.root);
    const double r = 50 * 1e-6; // the face's radius in mm
    const Vec2 tip = shapeAt(shapes, "clock/hour/hand").points.at(3);
    EXPECT_NEAR(glm::distance(tip, expectedTip({30, 30}, r * 0.55, 52.5)) / r, 0.0, 1e-9)
        << "the hour hand's tip, relative to the face's radius";
    EXPECT_NO_THROW(clocktest::clockPicture(1, 45, layout)) << "a sub-pixel clock still draws";
}

// Guards against garbage from huge coordinates (1e5 mm a unit: the face is 5 km across): the
// page sits inside the hub, and the canvas must clip before Cairo's fixed point overflows.
TEST(Extremes, Task4_HugeCanvasScale) {
    ClockLayout layout;
    layout.mmPerUnit = 1e5;
    layout.centre = {3e-4, 3e-4}; // the page's centre, (30, 30) mm
    ClockScene c = makeClock(layout);
    setTime(c, 1, 45);
    const auto shapes = flatten(*c.root);
    const double r = 50 * 1e5;
    const Vec2 tip = shapeAt(shapes, "clock/minute/hand").points.at(3);
    EXPECT_NEAR(glm::distance(tip, expectedTip({30, 30}, r * 0.82, 270)) / r, 0.0, 1e-12);
    const cg::Image img = clocktest::clockPicture(1, 45, layout);
    const glm::vec3 first = img.rgb(0, 0), last = img.rgb(img.width - 1, img.height - 1);
    EXPECT_LT(glm::distance(first, last), 1e-6f) << "the whole page is the hub's colour";
    EXPECT_LT(first.r, 0.5f) << "the hub is dark, not the white paper";
}

// Guards against a hand turned by 2*pi landing anywhere but on 12:00.
TEST(Extremes, Task5_HandAtFullTurn) {
    const Vec2 tip = applyToPoint(handTransform(360, 0.1, 0.8), {0, -1});
    EXPECT_NEAR(glm::distance(tip, Vec2(0, -0.8)), 0.0, 1e-12);
}
