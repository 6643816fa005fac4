// Lab 21-manipulators: the edges of the input domain (handouts/README.md lists them for this
// lab: drags starting or ending outside the ball, zero-length drags, coincident touches,
// touches 1e-6 apart) and the inputs each function must refuse. Each test names the failure
// it guards against.
#include "support.h"

using namespace manip;
using namespace mtest;

namespace {
const Ball kBall{{128, 128}, 96};

bool isIdentity(const Quat& q) {
    return q.w == 1 && q.x == 0 && q.y == 0 && q.z == 0;
}
} // namespace

// ---------------------------------------------------------------- Task 21.1

// Guards against: 0 / 0 when both fingers touch the same point (a NaN card that vanishes).
TEST(Extremes, Task1_CoincidentTouchesOnlyMove) {
    const Similarity2 s = touchSimilarity({30, 40}, {30, 40}, {50, 45}, {52, 47});
    EXPECT_EQ(s.scale, 1) << "coincident start touches: no scale (manipulators.h)";
    EXPECT_EQ(s.angle, 0) << "coincident start touches: no turn";
    EXPECT_TRUE(near(s.translation, Vec2(21, 6), 1e-12))
        << "coincident start touches move the card by the fingers' midpoint: (51, 46) - (30, 40)";
}

// Guards against: a threshold for "coincident" far too large (1e-3 mm, a pixel...), which
// drops the turn of fingers that are merely close, or a solve that loses its digits there.
TEST(Extremes, Task1_TouchesAMillionthApart) {
    const Vec2 p1(30, 40), p2 = p1 + Vec2(1e-6, 0);
    const Vec2 q1(31, 41), q2 = q1 + Vec2(0, 2e-6); // turned 90 degrees and doubled
    const Similarity2 s = touchSimilarity(p1, p2, q1, q2);
    EXPECT_NEAR(s.angle, M_PI / 2, 1e-8)
        << "touches 1e-6 mm apart are still two touches: their turn must be solved";
    EXPECT_NEAR(s.scale, 2, 1e-8);
    EXPECT_TRUE(near(apply(s, p1), q1, 1e-9)) << "p1 under finger 1";
    EXPECT_TRUE(near(apply(s, p2), q2, 1e-9)) << "p2 under finger 2";
}

// Guards against: the sign of the angle lost at half a turn (acos of the dot product).
TEST(Extremes, Task1_HalfTurnAndSwappedFingers) {
    const Similarity2 s = touchSimilarity({10, 10}, {20, 10}, {20, 10}, {10, 10});
    EXPECT_NEAR(std::fabs(s.angle), M_PI, 1e-12) << "fingers that swap places: half a turn";
    EXPECT_TRUE(near(apply(s, {10, 10}), Vec2(20, 10), 1e-12));
    const Similarity2 c = touchSimilarity({10, 10}, {20, 10}, {10, 10}, {10, 0});
    EXPECT_NEAR(c.angle, -M_PI / 2, 1e-12)
        << "a clockwise quarter turn is -pi/2: an angle from acos has no sign (§21.3)";
}

// Guards against: a card that jumps when the fingers lift and touch again (the interactor
// restarts from the card as it is, so only the solve's exactness shows).
TEST(Extremes, Task1_FingersDownAndUpDoNotJump) {
    Script s = emptyScript(Tool::Touch);
    s = parseScript("tool touch\ntouch 1 40 40\ntouch 2 60 40\ntouch 2 60 60\nlift 2\n"
                    "touch 2 60 60\nlift 1\ntouch 1 40 40\n",
                    "jump.txt");
    Interactor state(s);
    state.replay(s.events);
    // Turned 45 degrees about (40, 40), grown by sqrt(2): (60, 40) is now at (60, 60).
    EXPECT_TRUE(near(apply(state.card(), {60, 40}), Vec2(60, 60), 1e-9))
        << "putting fingers down where they were must not move the card";
}

// ---------------------------------------------------------------- Task 21.2

// Guards against: NaN from sqrt(1 - r^2) just outside the circle, or a point off the sphere.
TEST(Extremes, Task2_DragStartingOutsideTheBall) {
    const Vec2 from(300, 40), to(150, 120);
    const Quat q = trackballRotation(from, to, kBall);
    EXPECT_TRUE(sameRotation(q, glmTrackball(from, to, kBall), 1e-9))
        << "a drag from outside the ball starts on its rim (§21.4.1)";
}

// Guards against: the same at the drag's end, where a person lets the mouse run past the ball.
TEST(Extremes, Task2_DragEndingOutsideTheBall) {
    const Vec2 from(140, 120), to(-50, 400);
    const Quat q = trackballRotation(from, to, kBall);
    EXPECT_TRUE(sameRotation(q, glmTrackball(from, to, kBall), 1e-9))
        << "a drag out past the ball ends on its rim (§21.4.1)";
}

// Guards against: the rim mistaken for the sphere (outside points with z != 0).
TEST(Extremes, Task2_DragWhollyOutsideTurnsAboutTheViewAxis) {
    const Quat q = trackballRotation({300, 128}, {128, -100}, kBall);
    EXPECT_NEAR(std::hypot(q.x, q.y), 0, 1e-12)
        << "two points outside the ball are on the rim (z = 0): the turn is about z alone";
    EXPECT_NEAR(angleOf(q), M_PI / 2, 1e-12) << "from the rim's right to its top: 90 degrees";
}

// Guards against: normalizing a x b = 0 (NaN) on a drag that does not move.
TEST(Extremes, Task2_ZeroLengthDragIsNoRotation) {
    for (const Vec2& m : {Vec2(128, 128), Vec2(150, 90), Vec2(400, 128), Vec2(224, 128)}) {
        EXPECT_TRUE(isIdentity(trackballRotation(m, m, kBall)))
            << "a move from " << str(m) << " to itself must be exactly no rotation, got "
            << str(trackballRotation(m, m, kBall));
    }
}

// Guards against: a NaN axis when the two rim points are exactly opposite.
TEST(Extremes, Task2_OppositeRimPointsTurnHalfAboutZ) {
    const Quat q = trackballRotation({0, 128}, {256, 128}, kBall);
    EXPECT_TRUE(sameRotation(q, glm::angleAxis(M_PI, Vec3(0, 0, 1)), 1e-12))
        << "from the rim's left to its right: half a turn about the view axis (manipulators.h)";
}

// Guards against: acos(a . b), which rounds a move of a millionth of a pixel to no turn at
// all or to 1.5e-8 radians; atan2(|a x b|, a . b) keeps every digit.
TEST(Extremes, Task2_TinyMoveKeepsItsAngle) {
    const double d = 1e-6; // pixels
    const Quat q = trackballRotation({128, 128}, {128 + d, 128}, kBall);
    EXPECT_NEAR(angleOf(q), d / 96, 1e-6 * d / 96)
        << "a move of 1e-6 pixels from the centre turns by 1e-6 / 96 radians: the angle from "
           "atan2(|a x b|, a . b), not acos (§21.4.1)";
}

// Guards against: the ball's radius mixed up with its diameter, or the test done in pixels.
TEST(Extremes, Task2_JustInsideAndJustOutside) {
    const Vec3 in = ballPoint({128 + 95.999, 128}, kBall);
    EXPECT_GT(in.z, 0) << "95.999 pixels from the centre is inside a ball of radius 96";
    const Vec3 out = ballPoint({128 + 96.001, 128}, kBall);
    EXPECT_EQ(out.z, 0) << "96.001 pixels out is outside it: on the rim";
    EXPECT_NEAR(glm::length(in), 1, 1e-12);
    EXPECT_NEAR(glm::length(out), 1, 1e-12);
}

// ---------------------------------------------------------------- Task 21.3

// Guards against: a mouse event that does not move turning the object (a * a not 1, or NaN).
TEST(Extremes, Task3_ZeroLengthDragIsNoRotation) {
    for (const Vec2& m : {Vec2(128, 128), Vec2(150, 90), Vec2(400, 128)})
        EXPECT_TRUE(sameRotation(arcballRotation(m, m, kBall), Quat(1, 0, 0, 0), 1e-15))
            << "an arcball move from " << str(m) << " to itself is no rotation";
}

// Guards against: path independence lost where the drag leaves the ball (the rim points still
// compose exactly).
TEST(Extremes, Task3_ClosedDragThroughTheOutside) {
    Script s = emptyScript(Tool::Arcball);
    s.events = circleDrag(kBall, 1.5, 48); // wholly outside
    const Quat out = replayed(s);
    EXPECT_LT(angleOf(out), 1e-12) << "a closed drag outside the ball returns too (§21.4.2)";
    s = parseScript("tool arcball\npress 128 128\ndrag 300 128\ndrag 300 300\ndrag 100 -90\n"
                    "drag 128 128\nrelease\n",
                    "out-and-back.txt");
    EXPECT_LT(angleOf(replayed(s)), 1e-12)
        << "a drag that goes out of the ball and comes back to its start returns the object";
}

// ---------------------------------------------------------------- Task 21.4

// Guards against: dividing by the length of the projection when p is the axis itself.
TEST(Extremes, Task4_PointOnTheAxis) {
    EXPECT_TRUE(near(constrainToAxis({0, 0, 1}, {0, 0, 1}), Vec3(1, 0, 0), 1e-12))
        << "p on the view axis z: (1, 0, 0) (manipulators.h)";
    EXPECT_TRUE(near(constrainToAxis({0, 1, 0}, {0, 1, 0}), Vec3(-1, 0, 0), 1e-12))
        << "p on the axis y: (-axis.y, axis.x, 0) made unit";
    const Quat q = constrainedArcballRotation({128, 128}, {128, 128}, kBall, {0, 0, 1});
    EXPECT_TRUE(sameRotation(q, Quat(1, 0, 0, 0), 1e-15))
        << "a zero-length drag on the held axis is no rotation, not NaN";
}

// Guards against: a constraint that breaks the arcball's exact composition (a flip to the front
// taken as a turn).
TEST(Extremes, Task4_ClosedConstrainedDragReturns) {
    Script s = emptyScript(Tool::Constrained);
    s.events = circleDrag(kBall, 0.8, 64);
    EXPECT_LT(angleOf(replayed(s)), 1e-12)
        << "turns about one axis compose exactly: a closed constrained drag returns (§21.4.2)";
}

// ---------------------------------------------------------------- Task 21.5

// Guards against: a camera that creeps on mouse events that do not move (0 / 0 in the rates).
TEST(Extremes, Task5_ZeroLengthDragsLeaveTheCamera) {
    View v = emptyScript(Tool::Unicam).view;
    const cg::Camera pan = unicamPan(v, {0.3, 0.2, 0}, {100, 100}, {100, 100});
    EXPECT_TRUE(near(pan.position, v.camera.position, 0) && near(pan.target, v.camera.target, 0))
        << "a pan by nothing must not move the camera";
    const cg::Camera dolly = unicamDolly(v, {0.3, 0.2, 0}, {100, 100}, {100, 100});
    EXPECT_TRUE(near(dolly.position, v.camera.position, 1e-15))
        << "a dolly by nothing must not move the camera";
}

// Guards against: the camera passing through the grabbed point on a long drag up (a linear
// step towards it overshoots; the factor exp(-2 dy / height) never reaches 0).
TEST(Extremes, Task5_LongDollyNeverReachesThePoint) {
    View v = emptyScript(Tool::Unicam).view;
    const Vec3 grabbed(0, 0, 0);
    const cg::Camera c = unicamDolly(v, grabbed, {128, 2000}, {128, -2000});
    const double d = glm::distance(c.position, grabbed);
    EXPECT_GT(d, 0) << "the camera must stay in front of the grabbed point";
    EXPECT_NEAR(d / 6, std::exp(-2.0 * 4000 / 256), 1e-9 * d)
        << "the distance shrinks by exp(-2 dy / height), however far the drag";
    EXPECT_GT(glm::dot(c.target - c.position, grabbed - c.position), 0)
        << "the grabbed point is still in front";
}

// ---------------------------------------------------------------- Task 21.6

// Guards against: the orbit turning past the pole, where up and the view direction line up
// and the camera's frame (right = forward x up) is undefined.
TEST(Extremes, Task6_OrbitStopsShortOfThePole) {
    View v = emptyScript(Tool::Unicam).view;
    for (double dy : {1000.0, -1000.0}) {
        const cg::Camera c = unicamOrbit(v, {0, 0, 0}, {128, 128}, {128, 128 + dy});
        EXPECT_EQ(std::string(cg::cameraProblem(c)), "")
            << "an orbit by " << dy << " pixels must leave a usable camera";
        const double polar = std::acos(glm::dot(glm::normalize(c.target - c.position), c.up));
        EXPECT_GE(polar, kPoleMarginRadians - 1e-9) << "at least one degree from up";
        EXPECT_LE(polar, M_PI - kPoleMarginRadians + 1e-9) << "at least one degree from down";
        EXPECT_NEAR(std::min(polar, M_PI - polar), kPoleMarginRadians, 1e-9)
            << "a drag far past the pole stops exactly at the margin (manipulators.h)";
    }
}

// Guards against: an orbit by nothing that still moves the camera (the pole's clamp pushing it).
TEST(Extremes, Task6_ZeroLengthOrbitLeavesTheCamera) {
    View v = emptyScript(Tool::Unicam).view;
    v.camera.position = {2, 1, 5};
    const cg::Camera c = unicamOrbit(v, {0.5, 0, 0}, {40, 40}, {40, 40});
    EXPECT_TRUE(near(c.position, v.camera.position, 1e-12) && near(c.target, v.camera.target, 1e-12))
        << "an orbit by nothing must not move the camera";
}

// ---------------------------------------------------------------- refused input

TEST(BadInput, Task1_NonFiniteTouchesAreRefused) {
    expectRefused([] { touchSimilarity({NAN, 0}, {1, 0}, {0, 0}, {0, 1}); }, "",
                  "a touch at NaN");
    expectRefused([] { touchSimilarity({0, 0}, {1, 0}, {0, INFINITY}, {0, 1}); }, "",
                  "a touch at infinity");
}

TEST(BadInput, Task2_BallWithoutARadiusIsRefused) {
    for (double r : {0.0, -5.0, double(NAN), double(INFINITY)})
        expectRefused([&] { ballPoint({10, 10}, Ball{{0, 0}, r}); }, "",
                      "a ball of radius " + std::to_string(r));
    expectRefused([] { ballPoint({NAN, 10}, Ball{{0, 0}, 10}); }, "", "a mouse at NaN");
}

TEST(BadInput, Task4_AxisNotUnitIsRefused) {
    expectRefused([] { constrainToAxis({0, 0, 1}, {0, 2, 0}); }, "", "an axis of length 2");
    expectRefused([] { constrainToAxis({0, 0, 1}, {0, 0, 0}); }, "", "the zero axis");
    expectRefused([] { nearestAxis({0, 0, 1}, {}); }, "", "no axes to choose from");
}

TEST(BadInput, Task5_PointBehindTheCameraIsRefused) {
    const View v = emptyScript(Tool::Unicam).view; // at (0, 0, 6) looking down -z
    expectRefused([&] { unicamPan(v, {0, 0, 7}, {10, 10}, {20, 10}); }, "",
                  "a pan grabbing a point behind the camera");
    expectRefused([&] { unicamDolly(v, {0, 0, 6}, {10, 10}, {10, 0}); }, "",
                  "a dolly towards the camera's own position");
}

TEST(BadInput, Task6_FocusAtTheCameraIsRefused) {
    const View v = emptyScript(Tool::Unicam).view;
    expectRefused([&] { unicamOrbit(v, v.camera.position, {10, 10}, {20, 10}); }, "",
                  "an orbit about the camera's own position");
}
