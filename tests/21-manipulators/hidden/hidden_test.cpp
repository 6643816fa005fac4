// Hidden variants of lab 21-manipulators (instructor only: left out of the student release).
// Other touches, balls, drags and cameras than the visible tests use, so a submission that
// special-cases the visible ones loses these points.
#include "../support.h"

using namespace manip;
using namespace mtest;

TEST(Hidden, Task1_OtherTouches) {
    const Vec2 cases[][4] = {{{3.5, 88}, {101, 7.25}, {60, 61}, {12, 30}},
                             {{50, 50}, {50.000001, 50.000002}, {20, 80}, {20.000003, 79.999999}}};
    for (const auto& c : cases) {
        const Similarity2 s = touchSimilarity(c[0], c[1], c[2], c[3]);
        const Similarity2Reference t = umeyama(c[0], c[1], c[2], c[3]);
        for (const Vec2& x : {Vec2(0, 0), Vec2(70, 20)}) {
            EXPECT_TRUE(near(apply(s, x), t(x), 1e-6 * std::max(1.0, s.scale)))
                << "a hidden variant of two fingers";
        }
    }
}

TEST(Hidden, Task3_OtherBallsAndLoops) {
    Script s = emptyScript(Tool::Arcball, 400, 300);
    s.ball = Ball{{170, 160}, 75};
    // A closed zigzag in and out of the ball.
    s.events = parseScript("tool arcball\npress 170 160\ndrag 260 100\ndrag 300 250\n"
                           "drag 90 280\ndrag 20 20\ndrag 140 150\ndrag 170 160\nrelease\n",
                           "zigzag.txt")
                   .events;
    EXPECT_LT(angleOf(replayed(s)), 1e-12) << "a hidden variant: another ball, another loop";
    const Quat q = arcballRotation({120, 210}, {240, 120}, s.ball);
    EXPECT_TRUE(sameRotation(q, glmArcball({120, 210}, {240, 120}, s.ball), 1e-9));
}

TEST(Hidden, Task6_OtherCamera) {
    View v;
    v.camera.position = {-4, 3, -2};
    v.camera.target = {1, 0.5, 0};
    v.camera.up = {0, 2, 0}; // not unit
    v.camera.verticalFovDegrees = 55;
    v.width = 500;
    v.height = 260;
    const Vec3 focus(0.7, -0.2, 0.4);
    const Vec2 at = project(v, focus);
    View after = v;
    after.camera = unicamOrbit(v, focus, {10, 10}, {70, -25});
    EXPECT_TRUE(near(project(after, focus), at, 1e-9)) << "a hidden variant: the focus stays put";
    const Quat yaw = glm::angleAxis(-2 * M_PI * 60 / 500, Vec3(0, 1, 0));
    const cg::Camera c = unicamOrbit(v, focus, {10, 10}, {70, 10});
    EXPECT_TRUE(near(c.position, focus + yaw * (v.camera.position - focus), 1e-9))
        << "a hidden variant: up is made unit before it is turned about";
}
