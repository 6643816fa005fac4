// Lab 21-manipulators: unit and image tests. Test names carry the task ids of
// handouts/21-manipulators.md (Task1_ is Task 21.1). Expected values are worked out in the
// comments, or come from GLM's quaternion functions (glm::rotation, glm::angleAxis), from
// Eigen's umeyama, or from the tests' own ball point (support.h), never from the solution.
// Tolerances: 1e-12 for values worked by hand, 1e-9 against a reference or after a replay.
#include "support.h"

using namespace manip;
using namespace mtest;

namespace {

const Ball kBall{{128, 128}, 96};
// Mouse positions inside the ball, on its rim and outside it.
const Vec2 kMice[] = {{128, 128}, {150, 100}, {90, 170}, {200, 140}, {60, 60},
                      {224, 128}, {128, 20},  {300, 128}, {10, 250}, {128, 129}};

} // namespace

// ---------------------------------------------------------------- Task 21.1: two fingers

// p1 = (0, 0), p2 = (1, 0) to q1 = (1, 1), q2 = (1, 3): the fingers' line turns from x to y
// (+90 degrees) and doubles; the origin goes to (1, 1).
TEST(Unit, Task1_WorkedByHand) {
    const Similarity2 s = touchSimilarity({0, 0}, {1, 0}, {1, 1}, {1, 3});
    EXPECT_NEAR(s.scale, 2, 1e-12) << "the scale is |q2 - q1| / |p2 - p1| (§21.3)";
    EXPECT_NEAR(s.angle, M_PI / 2, 1e-12)
        << "the angle is the turn from p2 - p1 to q2 - q1; 0 here: the solve ignores the "
           "rotation (§21.3)";
    EXPECT_TRUE(near(s.translation, Vec2(1, 1), 1e-12)) << "the translation (§21.3)";
}

// Both touched points stay under the fingers, for pairs that turn, shrink and cross.
TEST(Unit, Task1_KeepsBothPointsUnderTheFingers) {
    const Vec2 cases[][4] = {{{10, 20}, {50, 25}, {12, 18}, {30, 60}},
                             {{60, 40}, {40, 60}, {20, 30}, {90, 10}},
                             {{5, 5}, {100, 80}, {60, 40}, {62, 41}},
                             {{30, 30}, {70, 30}, {70, 30}, {30, 30}}};
    for (const auto& c : cases) {
        const Similarity2 s = touchSimilarity(c[0], c[1], c[2], c[3]);
        EXPECT_TRUE(near(apply(s, c[0]), c[2], 1e-9))
            << "p1 must land under finger 1; a solve that ignores the rotation, or a "
               "translation taken before the turn, misses it (§21.3)";
        EXPECT_TRUE(near(apply(s, c[1]), c[3], 1e-9)) << "p2 must land under finger 2 (§21.3)";
        EXPECT_GT(s.angle, -M_PI - 1e-12);
        EXPECT_LE(s.angle, M_PI + 1e-12) << "the angle must be in (-pi, pi]";
    }
}

// Eigen's umeyama on the same two pairs: the same map at every point of the paper, within 1e-9.
TEST(Unit, Task1_MatchesEigenUmeyama) {
    const Vec2 cases[][4] = {{{10, 20}, {50, 25}, {12, 18}, {30, 60}},
                             {{80, 10}, {20, 70}, {33, 44}, {40, 41}},
                             {{0, 0}, {0, 10}, {5, 5}, {-20, 5}}};
    for (const auto& c : cases) {
        const Similarity2 s = touchSimilarity(c[0], c[1], c[2], c[3]);
        const Similarity2Reference t = umeyama(c[0], c[1], c[2], c[3]);
        EXPECT_NEAR(s.scale, t.scale(), 1e-9)
            << "the scale against Eigen's umeyama (§21.3)";
        for (const Vec2& x : {Vec2(0, 0), Vec2(100, 0), Vec2(37, 81)}) {
            EXPECT_TRUE(near(apply(s, x), t(x), 1e-9))
                << "the similarity differs from Eigen's umeyama at " << str(x)
                << ": the rotation ignored, or the translation not q1 - s R p1 (§21.3)";
        }
    }
}

// The interactor's replay of pinch.txt, step by step against the similarity worked from the
// script's own numbers: while both fingers are down, finger 1 went (45, 40) -> (44, 39) and
// finger 2 (75, 50) -> (70, 74); then finger 2 alone slid (70, 74) -> (90, 70).
TEST(Unit, Task1_PinchScriptReplays) {
    const Script s = dataScript("pinch.txt");
    Interactor state(s);
    state.replay(s.events);
    const Similarity2Reference both = umeyama({45, 40}, {75, 50}, {44, 39}, {70, 74});
    const Vec2 slide(20, -4);
    for (const Vec2& x : {Vec2(40, 33), Vec2(80, 57)}) {
        EXPECT_TRUE(near(apply(state.card(), x), both(x) + slide, 1e-9))
            << "the card after pinch.txt is not where the fingers put it (§21.3.3)";
    }
}

// ---------------------------------------------------------------- Task 21.2: the trackball

// The ball of radius 96 at (128, 128): its centre is the sphere's nearest point; 48 pixels up
// (y = 80 in the window) is y = 1/2, z = sqrt(3)/2; 48 to the left, x = -1/2.
TEST(Unit, Task2_BallPointWorkedByHand) {
    EXPECT_TRUE(near(ballPoint({128, 128}, kBall), Vec3(0, 0, 1), 1e-12))
        << "the ball's centre must land on (0, 0, 1) (§21.4.1)";
    EXPECT_TRUE(near(ballPoint({128, 80}, kBall), Vec3(0, 0.5, std::sqrt(0.75)), 1e-12))
        << "48 pixels up the window must be y = +1/2 on the sphere: window y runs down, so y "
           "must be flipped (§21.4.1)";
    EXPECT_TRUE(near(ballPoint({80, 128}, kBall), Vec3(-0.5, 0, std::sqrt(0.75)), 1e-12))
        << "48 pixels to the left must be x = -1/2: relative to the centre, in radii (§21.4.1)";
}

// On or outside the circle: the nearest rim point, z = 0 exactly.
TEST(Unit, Task2_BallPointOutsideIsOnTheRim) {
    EXPECT_TRUE(near(ballPoint({224, 128}, kBall), Vec3(1, 0, 0), 1e-12))
        << "a mouse exactly on the circle is on the rim";
    EXPECT_TRUE(near(ballPoint({128, 500}, kBall), Vec3(0, -1, 0), 1e-12))
        << "far below the ball: the rim's lowest point; a wrong radius in the inside/outside "
           "test lets points outside through (§21.4.1)";
    EXPECT_TRUE(near(ballPoint({128 + 120, 128 - 90}, kBall), Vec3(0.8, 0.6, 0), 1e-12))
        << "outside: the rim point in the mouse's direction, (x, y, 0) / |(x, y)| (§21.4.1)";
    EXPECT_TRUE(near(ballPoint({140, 128}, kBall), Vec3(0.125, 0, std::sqrt(1 - 0.015625)), 1e-12))
        << "12 pixels right of the centre of a ball of radius 96 is inside it: the "
           "inside/outside test must compare with the radius in the same units (§21.4.1)";
}

TEST(Unit, Task2_BallPointMatchesItsDefinition) {
    for (const Vec2& m : kMice) {
        const Vec3 p = ballPoint(m, kBall);
        EXPECT_TRUE(near(p, sphereBehind(m, kBall), 1e-12)) << "at " << str(m);
        EXPECT_NEAR(glm::length(p), 1, 1e-12) << "a ball point is of unit length";
    }
}

// The trackball's turn for one move is GLM's shortest rotation between the two sphere points.
TEST(Unit, Task2_TrackballMatchesGlmRotation) {
    for (const Vec2& a : kMice)
        for (const Vec2& b : kMice) {
            if (a == b) continue;
            if (glm::dot(sphereBehind(a, kBall), sphereBehind(b, kBall)) < -0.999) continue;
            EXPECT_TRUE(sameRotation(trackballRotation(a, b, kBall), glmTrackball(a, b, kBall),
                                     1e-9))
                << "from " << str(a) << " to " << str(b)
                << ": the trackball turns about a x b made unit (an axis not normalized gives "
                   "a quaternion that is not unit) by the angle between a and b (§21.4.1)";
        }
}

// The trackball's turn takes a to b: the book's definition, seen from the sphere.
TEST(Unit, Task2_TrackballCarriesAToB) {
    const Vec2 from(100, 150), to(170, 90);
    const Vec3 a = sphereBehind(from, kBall), b = sphereBehind(to, kBall);
    const Quat q = trackballRotation(from, to, kBall);
    EXPECT_TRUE(near(q * a, b, 1e-9)) << "the trackball's rotation must carry a to b (§21.4.1)";
}

// Drift: the trackball's moves do not compose to the drag's ends. A closed circle of 64 moves
// around 0.6 of the radius leaves the object turned; the tests' own composition of GLM's
// rotations gives how far. As the moves get small, the turn tends to the solid angle the loop
// encloses on the sphere, 2 pi (1 - cos t) with sin t = 0.6: 0.4 pi (72 degrees), about the
// sphere point where the drag started and ended, (0.6, 0, 0.8) (a ball rolled around a loop
// under a flat hand turns the same way).
TEST(Unit, Task2_TrackballDriftsOnAClosedDrag) {
    const std::vector<Event> loop = circleDrag(kBall, 0.6, 64);
    Script s = emptyScript(Tool::Trackball);
    s.events = loop;
    const Quat got = replayed(s);
    Quat want(1, 0, 0, 0);
    for (std::size_t k = 1; k + 1 < loop.size(); ++k)
        want = glmTrackball(loop[k - 1].at, loop[k].at, kBall) * want;
    EXPECT_TRUE(sameRotation(got, glm::normalize(want), 1e-9))
        << "the trackball after a closed drag of 64 moves (§21.4.1)";
    EXPECT_NEAR(angleOf(got), 0.4 * M_PI, 0.01)
        << "a trackball drifts on a closed drag by about the solid angle it encloses; one that "
           "does not is not applying the angle once per move (§21.4.1)";
    const Vec3 axis = glm::normalize(Vec3(got.x, got.y, got.z)) * (got.w < 0 ? -1.0 : 1.0);
    EXPECT_TRUE(near(axis, Vec3(0.6, 0, 0.8), 0.02)) << "about the drag's first sphere point";
}

// ---------------------------------------------------------------- Task 21.3: the arcball

TEST(Unit, Task3_TwiceTheAngle) {
    for (const Vec2& a : kMice)
        for (const Vec2& b : kMice) {
            if (a == b) continue;
            if (glm::dot(sphereBehind(a, kBall), sphereBehind(b, kBall)) < -0.999) continue;
            EXPECT_TRUE(sameRotation(arcballRotation(a, b, kBall), glmArcball(a, b, kBall), 1e-9))
                << "from " << str(a) << " to " << str(b)
                << ": the arcball turns by twice the angle between the sphere points, about "
                   "a x b; once is the trackball: the angle is not doubled (§21.4.2)";
        }
}

// A drag from the centre to 48 pixels right: a = (0, 0, 1), b = (1/2, 0, sqrt(3)/2), 30
// degrees apart; the arcball turns 60 degrees about +y.
TEST(Unit, Task3_WorkedByHand) {
    const Quat q = arcballRotation({128, 128}, {176, 128}, kBall);
    EXPECT_TRUE(sameRotation(q, glm::angleAxis(M_PI / 3, Vec3(0, 1, 0)), 1e-12))
        << "the arcball's turn for (0, 0, 1) -> (1/2, 0, sqrt(3)/2): 60 degrees about y: the "
           "quaternion (a . b, a x b) (§21.4.2)";
}

// Path independence: the moves of any drag compose to the turn from its first point to its
// last, so a closed drag ends where it started.
TEST(Unit, Task3_ClosedDragReturnsToStart) {
    Script s = emptyScript(Tool::Arcball);
    for (double share : {0.3, 0.6, 0.9, 1.3}) {
        s.events = circleDrag(kBall, share, 64);
        const Quat q = replayed(s);
        EXPECT_LT(angleOf(q) * 180 / M_PI, 1e-10)
            << "a closed arcball drag around " << share
            << " of the radius must return the object to where it started; it turned "
            << angleOf(q) * 180 / M_PI << " degrees: the angle is not doubled (§21.4.2)";
    }
}

TEST(Unit, Task3_MovesComposeToTheDragsEnds) {
    const Script s = dataScript("drag.txt");
    const Quat got = replayed(s);
    const Vec2 first = s.events.front().at, last = s.events[s.events.size() - 2].at;
    EXPECT_TRUE(sameRotation(got, glmArcball(first, last, s.ball), 1e-9))
        << "drag.txt's 12 arcball moves must compose to the one move from its first point to "
           "its last (§21.4.2)";
}

// ---------------------------------------------------------------- Task 21.4: held to an axis

TEST(Unit, Task4_ConstrainWorkedByHand) {
    EXPECT_TRUE(near(constrainToAxis({0.6, 0, 0.8}, {1, 0, 0}), Vec3(0, 0, 1), 1e-12))
        << "(0.6, 0, 0.8) held to x: its x removed, then made unit (§21.4.2)";
    EXPECT_TRUE(near(constrainToAxis({0.36, 0.48, 0.8}, {0, 0, 1}), Vec3(0.6, 0.8, 0), 1e-12))
        << "held to the view axis z: the point on the rim in its direction (§21.4.2)";
}

// (0, 1, 0) held to (0, 0.8, 0.6): its part along the axis taken away leaves (0, 0.36, -0.48),
// which faces away; turned to the front and made unit, (0, -0.6, 0.8).
TEST(Unit, Task4_ConstrainTurnsToTheFront) {
    EXPECT_TRUE(near(constrainToAxis({0, 1, 0}, {0, 0.8, 0.6}), Vec3(0, -0.6, 0.8), 1e-12))
        << "a constrained point with z < 0 is negated, onto the visible half of the circle "
           "(Shoemake's arcball; §21.4.2)";
}

TEST(Unit, Task4_NearestAxis) {
    const std::vector<Vec3> axes = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    EXPECT_EQ(nearestAxis({0.2, 0.9, std::sqrt(1 - 0.85)}, axes), 0u)
        << "(0.2, 0.9, 0.39) is nearest the circle about x (the smallest |p . axis|), not the "
           "axis itself (§21.4.2)";
    EXPECT_EQ(nearestAxis({0.0, 0.0, 1.0}, axes), 0u) << "the first of equals";
    EXPECT_EQ(nearestAxis({0.7, 0.1, std::sqrt(1 - 0.5)}, axes), 1u);
}

// Held to y, any drag turns only about y, by twice the angle between the constrained points.
TEST(Unit, Task4_TurnsOnlyAboutTheAxis) {
    const Vec3 y(0, 1, 0);
    for (const Vec2& a : kMice)
        for (const Vec2& b : kMice) {
            const Quat q = constrainedArcballRotation(a, b, kBall, y);
            const Vec3 ca = constrainToAxis(sphereBehind(a, kBall), y);
            const Vec3 cb = constrainToAxis(sphereBehind(b, kBall), y);
            const Quat half = glm::rotation(ca, cb);
            if (glm::dot(ca, cb) < -0.999) continue;
            EXPECT_TRUE(sameRotation(q, half * half, 1e-9))
                << "from " << str(a) << " to " << str(b)
                << ": the arcball of the points held to y (§21.4.2)";
            EXPECT_NEAR(std::hypot(q.x, q.z), 0, 1e-12) << "a turn held to y has no x or z part";
        }
}

TEST(Unit, Task4_ConstrainedScriptSpinsAboutY) {
    const Script s = dataScript("constrained.txt");
    const Quat q = replayed(s);
    EXPECT_NEAR(std::hypot(q.x, q.z), 0, 1e-12)
        << "constrained.txt's press is nearest y's circle; its drag must turn about y alone";
    EXPECT_GT(angleOf(q), 0.5) << "and it does turn (§21.4.2)";
}

// ---------------------------------------------------------------- Task 21.5: Unicam translates

namespace {
View testView() {
    View v;
    v.camera.position = {3, 2, 6};
    v.camera.target = {0.5, 0, 0};
    v.camera.up = {0, 1, 0};
    v.camera.verticalFovDegrees = 40;
    v.width = 320;
    v.height = 200;
    return v;
}
Vec3 forwardOf(const cg::Camera& c) {
    return glm::normalize(c.target - c.position);
}
} // namespace

TEST(Unit, Task5_PanKeepsThePointUnderTheCursor) {
    const View v = testView();
    const Vec3 grabbed(0.2, 0.4, -0.3);
    const Vec2 from = project(v, grabbed);
    for (const Vec2& d : {Vec2(25, 0), Vec2(0, -40), Vec2(-13, 17)}) {
        View after = v;
        after.camera = unicamPan(v, grabbed, from, from + d);
        EXPECT_TRUE(near(project(after, grabbed), from + d, 1e-9))
            << "after a pan by " << str(d)
            << " the grabbed point must be under the cursor; a camera moving with the cursor "
               "instead of against it sends the point the other way (§21.5.1)";
        EXPECT_TRUE(near(forwardOf(after.camera), forwardOf(v.camera), 1e-12))
            << "a pan only translates: the view direction does not change";
        EXPECT_TRUE(near(after.camera.target - after.camera.position,
                         v.camera.target - v.camera.position, 1e-12))
            << "position and target move together";
    }
}

// The pan moves the camera by the cursor's motion at the point's depth: 10 pixels at depth d
// are 10 d 2 tan(20 deg) / 200 world units, along the camera's right (here worked directly).
TEST(Unit, Task5_PanDistanceAtDepth) {
    View v;
    v.camera.position = {0, 0, 10};
    v.camera.target = {0, 0, 0};
    v.camera.verticalFovDegrees = 40;
    v.width = v.height = 200;
    const cg::Camera c = unicamPan(v, {0, 0, 0}, {100, 100}, {110, 100});
    const double d = 10 * 10 * 2 * std::tan(20 * M_PI / 180) / 200;
    EXPECT_TRUE(near(c.position, Vec3(-d, 0, 10), 1e-12))
        << "a pan 10 pixels right at depth 10 moves the camera " << d
        << " to the left: the pixel's size at the grabbed point's depth (§21.5.1)";
}

TEST(Unit, Task5_DollyTowardsTheGrabbedPoint) {
    const View v = testView();
    const Vec3 grabbed(0.2, 0.4, -0.3);
    const Vec2 at = project(v, grabbed);
    for (double dy : {30.0, -50.0, 200.0}) {
        View after = v;
        after.camera = unicamDolly(v, grabbed, at, at - Vec2(0, dy));
        const double want = std::exp(-2.0 * dy / 200) * glm::distance(v.camera.position, grabbed);
        EXPECT_NEAR(glm::distance(after.camera.position, grabbed), want, 1e-9)
            << "a dolly up by " << dy
            << " pixels multiplies the distance to the grabbed point by exp(-2 dy / height) "
               "(§21.5.1)";
        EXPECT_TRUE(near(project(after, grabbed), at, 1e-9))
            << "the camera moves along the line to the grabbed point: its picture stays put";
        EXPECT_TRUE(near(forwardOf(after.camera), forwardOf(v.camera), 1e-12))
            << "a dolly does not turn the camera: the target moves with it";
    }
}

// ---------------------------------------------------------------- Task 21.6: Unicam orbits

TEST(Unit, Task6_FocusStaysPut) {
    const View v = testView();
    const Vec3 focus(-0.4, 0.3, 0.2); // not the target: the pivot must be the focus
    const Vec2 at = project(v, focus);
    for (const Vec2& d : {Vec2(40, 0), Vec2(0, 30), Vec2(-25, -35)}) {
        View after = v;
        after.camera = unicamOrbit(v, focus, {100, 100}, Vec2(100, 100) + d);
        EXPECT_TRUE(near(project(after, focus), at, 1e-9))
            << "after an orbit by " << str(d)
            << " the focus must keep its place in the picture: a turn about the wrong pivot "
               "(the target, the camera, the origin) moves it (§21.5.2)";
        EXPECT_NEAR(glm::distance(after.camera.position, focus),
                    glm::distance(v.camera.position, focus), 1e-9)
            << "an orbit keeps the camera's distance to the focus";
    }
}

// Sideways only: a turn by -2 pi dx / width about up through the focus, as glm::angleAxis.
TEST(Unit, Task6_SidewaysTurnsAboutUp) {
    const View v = testView();
    const Vec3 focus(-0.4, 0.3, 0.2);
    const cg::Camera c = unicamOrbit(v, focus, {50, 60}, {130, 60});
    const Quat yaw = glm::angleAxis(-2 * M_PI * 80 / 320, Vec3(0, 1, 0));
    EXPECT_TRUE(near(c.position, focus + yaw * (v.camera.position - focus), 1e-9))
        << "80 of 320 pixels to the right: a quarter turn clockwise seen from above, about up "
           "through the focus (§21.5.2)";
    EXPECT_TRUE(near(c.target, focus + yaw * (v.camera.target - focus), 1e-9))
        << "the target turns with the camera";
}

// Up and down only: a turn by -pi dy / height about the camera's right axis.
TEST(Unit, Task6_UpAndDownTurnsAboutRight) {
    const View v = testView();
    const Vec3 focus(-0.4, 0.3, 0.2);
    const cg::Camera c = unicamOrbit(v, focus, {50, 60}, {50, 80});
    Vec3 right, up, forward;
    cameraFrame(v.camera, right, up, forward);
    const Quat pitch = glm::angleAxis(-M_PI * 20 / 200, right);
    EXPECT_TRUE(near(c.position, focus + pitch * (v.camera.position - focus), 1e-9))
        << "20 of 200 pixels down: a tenth of half a turn about the camera's right axis through "
           "the focus, the camera rising over it (§21.5.2)";
}

// ---------------------------------------------------------------- pictures

TEST(Images, Task1_Pinch) {
    cg::testing::expectMatchesReference("pinch", replayPicture(dataScript("pinch.txt")),
                                        kPictureHint);
}

TEST(Images, Task2_TrackballDrag) {
    Script s = dataScript("drag.txt");
    s.tool = Tool::Trackball;
    cg::testing::expectMatchesReference("trackball_drag", replayPicture(s), kPictureHint);
}

TEST(Images, Task3_ArcballDrag) {
    cg::testing::expectMatchesReference("arcball_drag", replayPicture(dataScript("drag.txt")),
                                        kPictureHint);
}

TEST(Images, Task3_Drift) {
    cg::testing::expectMatchesReference("drift", driftPicture(0.6, 64), kPictureHint);
}

TEST(Images, Task4_Constrained) {
    cg::testing::expectMatchesReference("constrained",
                                        replayPicture(dataScript("constrained.txt")), kPictureHint);
}

TEST(Images, Task6_Unicam) {
    cg::testing::expectMatchesReference("unicam", unicamPicture(), kPictureHint);
}

TEST(Images, Task6_OrbitScript) {
    cg::testing::expectMatchesReference("orbit", replayPicture(dataScript("orbit.txt")),
                                        kPictureHint);
}
