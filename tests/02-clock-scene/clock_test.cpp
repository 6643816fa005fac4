// Tests of lab 02-clock-scene. Suites: Unit (each task against values worked out by hand) and
// Images (the clock at several times of day and the order-of-transform picture, against
// references made by the solution). Extremes are in extremes_test.cpp. Test names carry the
// task id (Task1_ = Task 02.1) so a failure points at its paragraph of the handout.
#include "support.h"

using namespace clock2d;
using clocktest::expectedTip;
using clocktest::shapeAt;

namespace {

// Largest |a - b| over the nine entries.
double maxDifference(const Mat3& a, const Mat3& b) {
    double worst = 0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            worst = std::max(worst, std::fabs(a[c][r] - b[c][r]));
    return worst;
}

// A node with one square shape (corners (0,0), (1,0), (1,1), (0,1)) and no children.
std::shared_ptr<Node> squareNode(const std::string& name, const Mat3& transform) {
    auto n = std::make_shared<Node>();
    n->name = name;
    n->transform = transform;
    n->shapes.push_back({{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, glm::vec3(0.5f)});
    return n;
}

} // namespace

// ---------------------------------------------------------------- Task 02.1: hand angles

// 60 minutes are 360 degrees: 6 degrees a minute, clockwise from 12:00.
TEST(Unit, Task1_MinuteHandTurnsOnceAnHour) {
    const double cases[][2] = {{0, 0}, {15, 90}, {30, 180}, {45, 270}, {7.5, 45}, {59, 354}};
    for (const auto& c : cases)
        EXPECT_NEAR(handAngles(3, c[0]).minuteDegrees, c[1], 1e-12)
            << "at 3:" << c[0] << ": the minute hand turns 6 degrees a minute (§2.5)";
}

// On the hour the hour hand points at the hour: 30 degrees an hour, twelve hours a turn.
TEST(Unit, Task1_HourHandOnTheHour) {
    const double cases[][2] = {{3, 90}, {6, 180}, {9, 270}, {1, 30}, {15, 90}, {21, 270}};
    for (const auto& c : cases)
        EXPECT_NEAR(handAngles(c[0], 0).hourDegrees, c[1], 1e-12)
            << "at " << c[0] << ":00 the hour hand turns 30 degrees an hour; 15:00 is 3:00";
}

// At 1:45 the hour hand is three quarters of the way from 1 to 2: 30 + 0.75 * 30 = 52.5.
TEST(Unit, Task1_HourHandMovesWithTheMinutes) {
    EXPECT_NEAR(handAngles(1, 45).hourDegrees, 52.5, 1e-12)
        << "the hour hand moves with the minutes too: half a degree a minute, so at 1:45 it "
           "is at 52.5 degrees, not on the 1 (30) (§2.5)";
    EXPECT_NEAR(handAngles(1, 45).minuteDegrees, 270, 1e-12) << "the minute hand at 1:45";
    EXPECT_NEAR(handAngles(6, 30).hourDegrees, 195, 1e-12)
        << "at 6:30 the hour hand is half way from 6 to 7: the minutes move it too";
    EXPECT_NEAR(handAngles(10, 10).hourDegrees, 305, 1e-12) << "10:10: 300 + 10/2";
}

// ---------------------------------------------------------------- Task 02.2: two orders

// Scale first, then translate: (1, 1) -> (2, 3) -> (7, 10); the translation is untouched.
TEST(Unit, Task2_ScaleThenTranslate) {
    const Mat3 m = scaleThenTranslate({2, 3}, {5, 7});
    const Vec2 p = applyToPoint(m, {1, 1});
    EXPECT_NEAR(glm::distance(p, Vec2(7, 10)), 0.0, 1e-12)
        << "scale then translate took (1, 1) to (" << p.x << ", " << p.y
        << "), expected "
           "(7, 10). p' = M p: the transform applied first stands on the right, M = T S; the "
           "wrong order scales the translation too (§2.4.5)";
    Mat3 expected(1.0); // columns: (2, 0, 0), (0, 3, 0), (5, 7, 1)
    expected[0][0] = 2;
    expected[1][1] = 3;
    expected[2][0] = 5;
    expected[2][1] = 7;
    EXPECT_LE(maxDifference(m, expected), 1e-12) << "the order of T and S";
}

// Translate first, then scale: (1, 1) -> (6, 8) -> (12, 24); the translation is scaled.
TEST(Unit, Task2_TranslateThenScale) {
    const Vec2 p = applyToPoint(translateThenScale({2, 3}, {5, 7}), {1, 1});
    EXPECT_NEAR(glm::distance(p, Vec2(12, 24)), 0.0, 1e-12)
        << "translate then scale took (1, 1) to (" << p.x << ", " << p.y
        << "), expected "
           "(12, 24): M = S T, so the scale applies to the translation as well (§2.4.5)";
    const Vec2 origin = applyToPoint(translateThenScale({2, 3}, {5, 7}), {0, 0});
    EXPECT_NEAR(glm::distance(origin, Vec2(10, 21)), 0.0, 1e-12) << "the origin goes to S t";
}

// The orders agree when the scale is the identity, or when there is nothing to translate.
TEST(Unit, Task2_OrdersAgreeOnlyWhenTheyCommute) {
    EXPECT_LE(
        maxDifference(scaleThenTranslate({1, 1}, {4, -2}), translateThenScale({1, 1}, {4, -2})),
        1e-12);
    EXPECT_LE(
        maxDifference(scaleThenTranslate({3, 0.5}, {0, 0}), translateThenScale({3, 0.5}, {0, 0})),
        1e-12);
    EXPECT_GT(maxDifference(scaleThenTranslate({2, 2}, {1, 0}), translateThenScale({2, 2}, {1, 0})),
              0.5)
        << "with a scale of 2, translating first moves twice as far";
}

// ---------------------------------------------------------------- Task 02.3: the traversal

// A lone root: its own transform takes its shape to the world.
TEST(Unit, Task3_RootTransformApplies) {
    const auto root = squareNode("root", translation({3, 4}));
    const auto shapes = flatten(*root);
    ASSERT_EQ(shapes.size(), 1u) << "one node, one shape";
    EXPECT_EQ(shapes[0].path, "root");
    ASSERT_EQ(shapes[0].points.size(), 4u);
    EXPECT_NEAR(glm::distance(shapes[0].points[2], Vec2(4, 5)), 0.0, 1e-12)
        << "the corner (1, 1) under translation (3, 4)";
}

// Parent translates by (10, 0), child scales by 2: the child's point (1, 0) is scaled first
// (to (2, 0)), then moved with its parent (to (12, 0)). The other order gives (22, 0).
TEST(Unit, Task3_ComposesParentThenChild) {
    auto parent = std::make_shared<Node>();
    parent->name = "parent";
    parent->transform = translation({10, 0});
    parent->children.push_back(squareNode("child", scaling({2, 2})));
    const auto shapes = flatten(*parent);
    ASSERT_EQ(shapes.size(), 1u);
    EXPECT_EQ(shapes[0].path, "parent/child");
    const Vec2 p = shapes[0].points[1];
    EXPECT_NEAR(glm::distance(p, Vec2(12, 0)), 0.0, 1e-12)
        << "the child's corner (1, 0) landed at (" << p.x << ", " << p.y
        << "), expected "
           "(12, 0): toWorld = parent's toWorld * the child's own transform (the child's acts "
           "first); (22, 0) means the composition is in the wrong order (§2.4.5-2.4.6)";
    Mat3 expected = scaling({2, 2});
    expected[2] = glm::dvec3(10, 0, 1);
    EXPECT_LE(maxDifference(shapes[0].toWorld, expected), 1e-12) << "toWorld of the child";
}

// One template under two parents is drawn twice, once under each parent's transform.
TEST(Unit, Task3_TemplateInstancedTwice) {
    const auto templ = squareNode("square", Mat3(1.0));
    auto a = std::make_shared<Node>(), b = std::make_shared<Node>(),
         root = std::make_shared<Node>();
    a->name = "a";
    a->transform = translation({-5, 0});
    a->children.push_back(templ);
    b->name = "b";
    b->transform = translation({0, 7}) * scaling({3, 3});
    b->children.push_back(templ);
    root->name = "root";
    root->children = {a, b};
    const auto shapes = flatten(*root);
    ASSERT_EQ(shapes.size(), 2u) << "a template reached through two instances is drawn twice";
    EXPECT_EQ(shapes[0].path, "root/a/square");
    EXPECT_EQ(shapes[1].path, "root/b/square");
    EXPECT_NEAR(glm::distance(shapes[0].points[2], Vec2(-4, 1)), 0.0, 1e-12);
    EXPECT_NEAR(glm::distance(shapes[1].points[2], Vec2(3, 10)), 0.0, 1e-12)
        << "the corner (1, 1) scaled by 3, then moved up 7";
}

// Depth first, a node's own shapes before its children's, so later shapes are drawn on top.
TEST(Unit, Task3_DepthFirstOrder) {
    auto root = squareNode("r", Mat3(1.0));
    auto x = squareNode("x", Mat3(1.0));
    x->children.push_back(squareNode("y", Mat3(1.0)));
    root->children = {x, squareNode("z", Mat3(1.0))};
    const auto shapes = flatten(*root);
    ASSERT_EQ(shapes.size(), 4u);
    const char* expected[] = {"r", "r/x", "r/x/y", "r/z"};
    for (int i = 0; i < 4; ++i)
        EXPECT_EQ(shapes[i].path, expected[i]) << "shape " << i;
}

// The clock's shapes: two discs, the marker, the two hand instances of one template, the hub.
TEST(Unit, Task3_ClockHasEveryInstance) {
    ClockScene c = makeClock();
    setTime(c, 1, 45);
    const auto shapes = flatten(*c.root);
    const char* expected[] = {"clock/rim/disc",  "clock/face/disc",   "clock/marker/disc",
                              "clock/hour/hand", "clock/minute/hand", "clock/hub/disc"};
    ASSERT_EQ(shapes.size(), 6u);
    for (int i = 0; i < 6; ++i)
        EXPECT_EQ(shapes[i].path, expected[i]) << "shape " << i;
}

// ---------------------------------------------------------------- Task 02.4: design to paper

// Design y runs down from the page's top; paper y runs up from its bottom.
TEST(Unit, Task4_FlipsY) {
    const Mat3 m = designToPaper(0.5, 60);
    const Vec2 top = applyToPoint(m, {0, 0}), lower = applyToPoint(m, {0, 10});
    EXPECT_NEAR(glm::distance(top, Vec2(0, 60)), 0.0, 1e-12)
        << "the design origin (top left) should land at the paper's top left (0, 60); it "
           "landed at ("
        << top.x << ", " << top.y << "): flip y, y_paper = H - k y (§2.4.4-2.4.5)";
    EXPECT_NEAR(glm::distance(lower, Vec2(0, 55)), 0.0, 1e-12)
        << "10 units down the page is 5 mm lower on the paper: flip y (§2.4.4-2.4.5)";
}

// One design unit is mmPerUnit millimetres, in x and in y.
TEST(Unit, Task4_ScalesUnitsToMillimetres) {
    const Mat3 m = designToPaper(0.5, 60);
    EXPECT_NEAR(glm::distance(applyToPoint(m, {10, 0}), Vec2(5, 60)), 0.0, 1e-12);
    EXPECT_NEAR(glm::distance(applyToPoint(m, {120, 120}), Vec2(60, 0)), 0.0, 1e-12)
        << "the bottom right corner of a 120-unit page at 0.5 mm a unit";
    EXPECT_NEAR(glm::distance(applyToPoint(designToPaper(2, 30), {3, 4}), Vec2(6, 22)), 0.0, 1e-12);
}

// ---------------------------------------------------------------- Task 02.5: hands

// At 12:00 the template is only sized: its tip (0, -1) goes to (0, -length).
TEST(Unit, Task5_HandAtTwelve) {
    const Mat3 m = handTransform(0, 0.1, 0.8);
    EXPECT_NEAR(glm::distance(applyToPoint(m, {0, -1}), Vec2(0, -0.8)), 0.0, 1e-12);
    EXPECT_NEAR(glm::distance(applyToPoint(m, {0.5, 0}), Vec2(0.05, 0)), 0.0, 1e-12)
        << "the template is 1 wide: its edge at x = 0.5 goes to half the width";
}

// At 3:00 (90 degrees clockwise; y is down) the tip points right, a whole length away.
TEST(Unit, Task5_HandAtThree) {
    const Mat3 m = handTransform(90, 0.1, 0.8);
    const Vec2 tip = applyToPoint(m, {0, -1});
    EXPECT_NEAR(glm::distance(tip, Vec2(0.8, 0)), 0.0, 1e-12)
        << "at 90 degrees the tip should be at (0.8, 0); it is at (" << tip.x << ", " << tip.y
        << "). Scale the template first, then rotate: R S; S R stretches the turned hand "
           "along the page's axes (§2.4.6)";
    EXPECT_NEAR(glm::distance(applyToPoint(m, {0.5, 0}), Vec2(0, 0.05)), 0.0, 1e-12);
}

// At any angle the hand keeps its length and width: a rotation moves, it does not stretch.
TEST(Unit, Task5_HandKeepsItsShapeAtAnyAngle) {
    for (double deg : {17.0, 52.5, 143.0, 270.0, 301.0}) {
        const Mat3 m = handTransform(deg, 0.1, 0.8);
        EXPECT_NEAR(glm::length(applyToPoint(m, {0, -1})), 0.8, 1e-12)
            << "at " << deg << " degrees: scale before rotating (R S)";
        EXPECT_NEAR(glm::length(applyToPoint(m, {0.5, 0})), 0.05, 1e-12) << deg;
        const Vec2 tip = applyToPoint(m, {0, -1});
        const double a = deg * M_PI / 180; // clockwise with y down: (sin a, -cos a)
        EXPECT_NEAR(glm::distance(tip, 0.8 * Vec2(std::sin(a), -std::cos(a))), 0.0, 1e-12) << deg;
    }
}

// The clock's hands at 1:45 on the paper: the face's centre is (30, 30) mm, its radius 25 mm;
// the hour hand is 0.55 radii long, the minute hand 0.82 (scene.cpp). The tip is the hand
// template's point 3.
TEST(Unit, Task5_HandTipsOnThePaperAt1_45) {
    ClockScene c = makeClock();
    setTime(c, 1, 45);
    const auto shapes = flatten(*c.root);
    const Vec2 minute = shapeAt(shapes, "clock/minute/hand").points.at(3);
    const Vec2 hour = shapeAt(shapes, "clock/hour/hand").points.at(3);
    EXPECT_NEAR(glm::distance(minute, Vec2(9.5, 30)), 0.0, 1e-9)
        << "at 1:45 the minute hand points to 9 o'clock: tip at (9.5, 30) mm";
    EXPECT_NEAR(glm::distance(hour, expectedTip({30, 30}, 25 * 0.55, 52.5)), 0.0, 1e-9)
        << "at 1:45 the hour hand is at 52.5 degrees; it is at (" << hour.x << ", " << hour.y
        << ")";
    // The 12:00 dot is an instance of the disc template: its centre is its toWorld's origin.
    const Vec2 marker = Vec2(shapeAt(shapes, "clock/marker/disc").toWorld[2]);
    EXPECT_NEAR(glm::distance(marker, Vec2(30, 30 + 25 * 0.82)), 0.0, 1e-9)
        << "the 12:00 marker belongs at the top of the face";
}

// ---------------------------------------------------------------- Images

TEST(Images, Task5_ClockAt1_45) {
    cg::testing::expectMatchesReference("clock_1_45", clocktest::clockPicture(1, 45),
                                        clocktest::kClockHint);
}
TEST(Images, Task5_ClockAt3_00) {
    cg::testing::expectMatchesReference("clock_3_00", clocktest::clockPicture(3, 0),
                                        clocktest::kClockHint);
}
TEST(Images, Task5_ClockAt10_10) {
    cg::testing::expectMatchesReference("clock_10_10", clocktest::clockPicture(10, 10),
                                        clocktest::kClockHint);
}
TEST(Images, Task5_ClockAt6_30) {
    cg::testing::expectMatchesReference("clock_6_30", clocktest::clockPicture(6, 30),
                                        clocktest::kClockHint);
}

// The clock centred on the page's bottom left corner: only a quarter of it is on the page
// (handouts/README.md: clipping to the canvas bounds; the canvas clips, the traversal must not).
TEST(Images, Task3_ClippedAtTheCorner) {
    ClockLayout layout;
    layout.centre = {0, 120};
    cg::testing::expectMatchesReference("clipped_corner", clocktest::clockPicture(1, 45, layout),
                                        clocktest::kClockHint);
}

// The house as it is (grey), scaled then translated (blue), translated then scaled (red).
TEST(Images, Task2_OrdersPicture) {
    cg::Canvas canvas(60, 60);
    drawScene(*makeOrdersScene({2, 1.5}, {8, 14}), canvas);
    cg::testing::expectMatchesReference(
        "orders", canvas.render(2.0f),
        "blue and red swapped or on top of each other: the two orders of Task 02.2 are "
        "mixed up (the transform applied first stands on the right, §2.4.5)");
}
