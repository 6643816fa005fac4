// Tests of lab 11-rotations. Suites: Unit (each task against values worked out by hand or by
// the long-double references of reference.h), Images (pose pictures against references made by
// the solution) and Extremes (extremes_test.cpp). Test names carry the task id (Task1_ = Task
// 11.1) so a failure points at its paragraph. No test of one task calls another task's
// function: each task's points depend on its own code alone (Task 11.5 uses slerp, as its
// header says it must, so its messages say to fix Task 11.4 first).
#include "cg/testing.h"
#include "pictures.h"
#include "reference.h"
#include "rotations.h"
#include <cmath>
#include <gtest/gtest.h>
#include <string>
#include <vector>

using namespace rotations;
using ref::L;
using ref::LQuat;
using ref::LV;

namespace {

const double kHalfPi = M_PI / 2;

// |a - b| for vectors, worked out in long double.
double distance(const Vec3& a, const LV& b) {
    return double(glm::length(LV(a) - b));
}

// How far two unit quaternions are as rotations: the angle of the rotation between them.
double rotationDistance(const Quat& a, const LQuat& b) {
    return double(ref::angleBetween(ref::toL(a), b));
}

// The distance between two quaternions as 4-vectors, and the same for -b: either sign of a
// quaternion describes the rotation, but a function that promises a sign must keep it.
double quatDistance(const Quat& a, const LQuat& b) {
    const LQuat d{a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z};
    return double(ref::norm(d));
}
double signlessDistance(const Quat& a, const LQuat& b) {
    return std::min(quatDistance(a, b), quatDistance(a, ref::neg(b)));
}

} // namespace

// ---------------------------------------------------------------- Task 11.1: Euler angles

// A quarter turn about each axis alone, by hand: Rx(90) takes y to z, Ry(90) takes z to x,
// Rz(90) takes x to y (right-handed: counter-clockwise seen from the axis's tip).
TEST(Unit, Task1_EachAngleTurnsAboutItsOwnAxis) {
    const char* why = "each angle is a right-handed turn about its own axis: Rx(90) y = z, "
                      "Ry(90) z = x, Rz(90) x = y; check the signs of the sines (§11.2.2)";
    EXPECT_LT(distance(matrixFromEuler({kHalfPi, 0, 0}) * Vec3(0, 1, 0), LV(0, 0, 1)), 1e-15)
        << "roll: " << why;
    EXPECT_LT(distance(matrixFromEuler({0, kHalfPi, 0}) * Vec3(0, 0, 1), LV(1, 0, 0)), 1e-15)
        << "pitch: " << why;
    EXPECT_LT(distance(matrixFromEuler({0, 0, kHalfPi}) * Vec3(1, 0, 0), LV(0, 1, 0)), 1e-15)
        << "yaw: " << why;
}

// Roll and yaw both 90 degrees, by hand. Roll first: x stays, y goes to z, z to -y; then yaw
// takes x to y, leaves z, takes -y to x. So R x = y, R y = z, R z = x. Applied in the other
// order (Rx Rz), x would go to z instead.
TEST(Unit, Task1_RollComesFirstYawLast) {
    const Mat3 r = matrixFromEuler({kHalfPi, 0, kHalfPi});
    const char* why = "wrong order of the factors: R = Rz(yaw) Ry(pitch) Rx(roll), so roll acts "
                      "first and yaw last (§11.2.2; matrices act on column vectors)";
    EXPECT_LT(distance(r * Vec3(1, 0, 0), LV(0, 1, 0)), 1e-15) << why;
    EXPECT_LT(distance(r * Vec3(0, 1, 0), LV(0, 0, 1)), 1e-15) << why;
    EXPECT_LT(distance(r * Vec3(0, 0, 1), LV(1, 0, 0)), 1e-15) << why;
}

// Against the product of the three axis rotations, worked out in long double.
TEST(Unit, Task1_MatrixIsTheProductOfTheAxisRotations) {
    for (double roll : {-2.9, -0.7, 0.4, 2.2})
        for (double pitch : {-1.5, -0.3, 0.9})
            for (double yaw : {-1.9, 0.1, 3.0})
                EXPECT_LT(
                    ref::maxDiff(matrixFromEuler({roll, pitch, yaw}), ref::euler(roll, pitch, yaw)),
                    1e-15)
                    << "roll " << roll << ", pitch " << pitch << ", yaw " << yaw
                    << ": R = Rz(yaw) Ry(pitch) Rx(roll) (§11.2.2)";
}

// Inside the ranges, away from gimbal lock and from +-pi, the angles are unique: they come back.
TEST(Unit, Task1_RecoversTheAngles) {
    for (double roll : {-2.5, -1.0, 0.0, 0.3, 2.0})
        for (double pitch : {-1.2, -0.4, 0.0, 0.7, 1.3})
            for (double yaw : {-3.0, -0.5, 1.0, 2.9}) {
                const EulerAngles e = eulerFromMatrix(Mat3(ref::euler(roll, pitch, yaw)));
                const char* why = "read the angles off the entries of Rz Ry Rx with atan2 "
                                  "(§11.2.2); the bottom row is (-sin p, cos p sin r, cos p cos r)";
                EXPECT_NEAR(e.roll, roll, 1e-13) << why;
                EXPECT_NEAR(e.pitch, pitch, 1e-13) << why;
                EXPECT_NEAR(e.yaw, yaw, 1e-13) << why;
            }
}

// Any rotation at all: angles in their ranges that reproduce the matrix.
TEST(Unit, Task1_AnyRotationHasAnglesInTheirRanges) {
    for (const LQuat& q : ref::spreadRotations(300, 11)) {
        const Mat3 m(ref::matrixOf(q));
        const EulerAngles e = eulerFromMatrix(m);
        EXPECT_LE(std::fabs(e.roll), M_PI) << "roll in [-pi, pi]";
        EXPECT_LE(std::fabs(e.pitch), kHalfPi + 1e-15) << "pitch in [-pi/2, pi/2]";
        EXPECT_LE(std::fabs(e.yaw), M_PI) << "yaw in [-pi, pi]";
        EXPECT_LT(ref::maxDiff(ref::euler(e.roll, e.pitch, e.yaw), ref::toL(m)), 2e-15)
            << "the angles do not reproduce the matrix they came from (§11.2.2)";
    }
}

// ---------------------------------------------------------------- Task 11.2: axis and angle

// A quarter turn about z, by hand: x to y, y to -x, z stays.
TEST(Unit, Task2_QuarterTurnAboutZ) {
    const Mat3 r = matrixFromAxisAngle({{0, 0, 1}, kHalfPi});
    const char* why = "Rodrigues: R v = cos v + sin (a x v) + (1 - cos)(a . v) a (§11.2.3)";
    EXPECT_LT(distance(r * Vec3(1, 0, 0), LV(0, 1, 0)), 1e-15) << why;
    EXPECT_LT(distance(r * Vec3(0, 1, 0), LV(-1, 0, 0)), 1e-15) << why;
    EXPECT_LT(distance(r * Vec3(0, 0, 1), LV(0, 0, 1)), 1e-15) << why;
}

// A third of a turn about the diagonal (1, 1, 1)/sqrt(3) takes x to y, y to z and z to x: the
// three axes are alike seen from the diagonal, and counter-clockwise they come in that order.
TEST(Unit, Task2_ThirdOfATurnAboutTheDiagonalCyclesTheAxes) {
    const Mat3 r = matrixFromAxisAngle({glm::normalize(Vec3(1, 1, 1)), 2 * M_PI / 3});
    const char* why = "a third of a turn about (1,1,1) cycles x -> y -> z -> x (§11.2.3)";
    EXPECT_LT(distance(r * Vec3(1, 0, 0), LV(0, 1, 0)), 4e-16) << why;
    EXPECT_LT(distance(r * Vec3(0, 1, 0), LV(0, 0, 1)), 4e-16) << why;
    EXPECT_LT(distance(r * Vec3(0, 0, 1), LV(1, 0, 0)), 4e-16) << why;
}

TEST(Unit, Task2_RodriguesMatchesTheReference) {
    int i = 0;
    for (const LQuat& q : ref::spreadRotations(100, 21)) {
        const Vec3 axis = glm::normalize(Vec3(q.x, q.y, q.z));
        const double angle = -6.0 + 0.12 * i++; // -6 to 6 radians, more than a turn each way
        EXPECT_LT(ref::maxDiff(matrixFromAxisAngle({axis, angle}),
                               ref::rotationAbout(ref::toL(axis), angle)),
                  1e-15)
            << "axis " << ref::str(axis) << ", angle " << angle << " (§11.2.3)";
    }
}

// Every rotation away from the delicate ends: the axis and the angle come back.
TEST(Unit, Task2_RecoversAxisAndAngle) {
    int i = 0;
    for (const LQuat& q : ref::spreadRotations(100, 22)) {
        const LV axis = glm::normalize(LV(q.x, q.y, q.z));
        const L angle = 0.01L + (ref::kPi - 0.02L) * L(i++) / 99; // 0.01 to pi - 0.01
        const AxisAngle got = axisAngleFromMatrix(Mat3(ref::rotationAbout(axis, angle)));
        EXPECT_NEAR(got.angle, double(angle), 1e-14) << "angle (§11.2.4)";
        EXPECT_LT(distance(got.axis, axis), 1e-13)
            << "angle " << double(angle) << ": the axis is the antisymmetric part "
            << "(R32 - R23, R13 - R31, R21 - R12) / (2 sin angle) (§11.2.4)";
    }
}

TEST(Unit, Task2_IdentityHasAngleZero) {
    const AxisAngle got = axisAngleFromMatrix(Mat3(1.0));
    EXPECT_EQ(got.angle, 0.0) << "the identity turns by nothing";
    EXPECT_NEAR(glm::length(got.axis), 1.0, 1e-15)
        << "angle 0: any axis will do, but it must be a unit vector, not (0, 0, 0) or NaN";
}

// A turn by -1 radian about a is the turn by +1 about -a: the angle comes back in [0, pi].
TEST(Unit, Task2_AngleIsBetweenZeroAndPi) {
    const LV a = glm::normalize(LV(2, -1, 3));
    for (L angle : {-1.0L, -3.0L, 4.0L, 2 * ref::kPi - 0.5L}) {
        const AxisAngle got = axisAngleFromMatrix(Mat3(ref::rotationAbout(a, angle)));
        // -1 about a is 1 about -a; 4 about a is 2 pi - 4 about -a; 2 pi - 0.5 is 0.5 about -a.
        const L folded = std::remainder(angle, 2 * ref::kPi);
        EXPECT_NEAR(got.angle, double(std::fabs(folded)), 1e-14)
            << "the angle must be in [0, pi]: a negative turn is a positive one about -axis";
        EXPECT_LT(distance(got.axis, folded < 0 ? -a : a), 1e-14);
    }
}

// ---------------------------------------------------------------- Task 11.3: quaternions

// By hand: a quarter turn about z is (cos 45, 0, 0, sin 45); a half turn about x is (0, 1, 0, 0)
// (cos 90 in double is 6e-17, not 0).
TEST(Unit, Task3_QuaternionTakesHalfTheAngle) {
    const char* why = "q = (cos(angle/2), sin(angle/2) axis): half the angle (§11.2.6)";
    const double h = std::sqrt(0.5);
    EXPECT_LT(quatDistance(quatFromAxisAngle({{0, 0, 1}, kHalfPi}), {h, 0, 0, h}), 2e-16) << why;
    EXPECT_LT(quatDistance(quatFromAxisAngle({{1, 0, 0}, M_PI}), {0, 1, 0, 0}), 2e-16) << why;
    const LV a = glm::normalize(LV(1, -2, 2));
    EXPECT_LT(quatDistance(quatFromAxisAngle({Vec3(a), 1.0}), ref::quatAbout(a, 1.0L)), 3e-16)
        << why;
}

// By hand: (cos 45, 0, 0, sin 45) is the quarter turn about z, x to y; then against the
// reference (which goes through the axis and the angle) for rotations spread over all.
TEST(Unit, Task3_MatrixFromQuaternionMatchesTheReference) {
    const double h = std::sqrt(0.5);
    const char* why = "R v is the vector part of q v q*: write it out for v = x, y, z to get "
                      "R's columns (§11.2.6)";
    EXPECT_LT(distance(matrixFromQuat({h, 0, 0, h}) * Vec3(1, 0, 0), LV(0, 1, 0)), 4e-16) << why;
    EXPECT_LT(distance(matrixFromQuat({h, 0, 0, h}) * Vec3(0, 1, 0), LV(-1, 0, 0)), 4e-16) << why;
    for (const LQuat& q : ref::spreadRotations(200, 31))
        EXPECT_LT(ref::maxDiff(matrixFromQuat(ref::toDouble(q)), ref::matrixOf(q)), 2e-15)
            << ref::str(ref::toDouble(q)) << ": " << why;
}

TEST(Unit, Task3_QuaternionFromMatrixRoundTrips) {
    for (LQuat q : ref::spreadRotations(300, 32)) {
        if (q.w < 0) q = ref::neg(q); // the header promises w >= 0
        const Quat got = quatFromMatrix(Mat3(ref::matrixOf(q)));
        EXPECT_GE(got.w, 0.0) << "the quaternion of a matrix is chosen with w >= 0";
        EXPECT_LT(quatDistance(got, q), 2e-15) << "expected " << ref::str(ref::toDouble(q))
                                               << ", got " << ref::str(got) << " (§11.2.6)";
    }
}

// By hand, with c = s = sqrt(1/2): a = (c, 0, 0, s) is a quarter turn about z, b = (c, s, 0, 0)
// a quarter turn about x. a b = (c c, c (s, 0, 0) + c (0, 0, s) + (0, 0, s) x (s, 0, 0))
// = (1/2, 1/2, 1/2, 1/2): b first takes y to z, then a leaves z, so y goes to z, the third of
// a turn about the diagonal. b a = (1/2, 1/2, -1/2, 1/2) is another rotation.
TEST(Unit, Task3_ProductIsBFirstThenA) {
    const double h = std::sqrt(0.5);
    const Quat a{h, 0, 0, h}, b{h, h, 0, 0};
    const char* why = "quaternion product in the wrong order: multiply(a, b) is b first, then a, "
                      "like the matrix product A B (§11.2.6)";
    EXPECT_LT(quatDistance(multiply(a, b), {0.5L, 0.5L, 0.5L, 0.5L}), 3e-16) << why;
    EXPECT_LT(quatDistance(multiply(b, a), {0.5L, 0.5L, -0.5L, 0.5L}), 3e-16) << why;
}

// Against the reference product in both precisions, and without normalizing: (2, 0, 0, 0)
// times (0, 0, 3, 0) is (0, 0, 6, 0).
TEST(Unit, Task3_ProductMatchesTheReference) {
    const auto qs = ref::spreadRotations(100, 33);
    for (size_t i = 0; i + 1 < qs.size(); ++i) {
        const LQuat want = ref::product(qs[i], qs[i + 1]);
        EXPECT_LT(quatDistance(multiply(ref::toDouble(qs[i]), ref::toDouble(qs[i + 1])), want),
                  1e-15);
        const QuatT<float> fa{float(qs[i].w), float(qs[i].x), float(qs[i].y), float(qs[i].z)};
        const QuatT<float> fb{float(qs[i + 1].w), float(qs[i + 1].x), float(qs[i + 1].y),
                              float(qs[i + 1].z)};
        const QuatT<float> f = multiply(fa, fb);
        EXPECT_LT(quatDistance({f.w, f.x, f.y, f.z}, want), 1e-6) << "in float";
    }
    const Quat p = multiply(Quat{2, 0, 0, 0}, Quat{0, 0, 3, 0});
    EXPECT_EQ(p.w, 0.0);
    EXPECT_EQ(p.y, 6.0) << "multiply is the plain product: no normalizing inside it";
}

// ---------------------------------------------------------------- Task 11.4: slerp

namespace {
// Two keys 2.4 radians apart as rotations, with dot(a, b) > 0.
LQuat keyA() {
    return ref::quatAbout(LV(0.3L, -0.5L, 0.8L), 0.7L);
}
LQuat keyB() {
    return ref::quatAbout(LV(-0.6L, 0.2L, 0.4L), 2.2L);
}
} // namespace

TEST(Unit, Task4_StartsAndEndsAtTheKeys) {
    const Quat a = ref::toDouble(keyA()), b = ref::toDouble(keyB());
    EXPECT_LT(quatDistance(slerp(a, b, 0), keyA()), 1e-15) << "slerp(a, b, 0) is a";
    EXPECT_LT(signlessDistance(slerp(a, b, 1), keyB()), 1e-15) << "slerp(a, b, 1) is b (or -b)";
}

// By hand: from the identity to the quarter turn about z, a third of the way is the turn by
// 30 degrees, (cos 15, 0, 0, sin 15). A normalized linear interpolation would give
// (2/3 + c/3, 0, 0, c/3) normalized, c = cos 45 = sin 45: a turn by 2 atan(c / (2 + c)) = 29.3
// degrees instead.
TEST(Unit, Task4_AThirdOfAQuarterTurnIsThirtyDegrees) {
    const double h = std::sqrt(0.5);
    const LQuat want = ref::quatAbout(LV(0, 0, 1), ref::kPi / 6);
    EXPECT_LT(quatDistance(slerp(Quat{1, 0, 0, 0}, Quat{h, 0, 0, h}, 1.0 / 3), want), 2e-16)
        << "slerp at t = 1/3 of a quarter turn must turn by 30 degrees: weight the keys by "
           "sin((1 - t) W) / sin W and sin(t W) / sin W, W the angle between them on the "
           "3-sphere (§11.2.6); a normalized lerp is not slerp";
}

// The rotation from a to slerp(a, b, t) turns by t times the angle from a to b, for every t:
// constant angular speed.
TEST(Unit, Task4_SlerpHasConstantAngularSpeed) {
    const Quat a = ref::toDouble(keyA()), b = ref::toDouble(keyB());
    const L whole = ref::angleBetween(keyA(), keyB());
    for (double t : {0.1, 0.25, 0.4, 0.5, 0.75, 0.9}) {
        const Quat s = slerp(a, b, t);
        EXPECT_NEAR(rotationDistance(a, ref::toL(s)), double(t * whole), 1e-14)
            << "at t = " << t << ": not constant angular speed; a normalized lerp speeds up in "
            << "the middle, slerp does not (weights sin((1 - t) W) / sin W, §11.2.6)";
        EXPECT_LT(quatDistance(s, ref::slerp(keyA(), keyB(), t)), 1e-15) << "t = " << t;
        EXPECT_NEAR(double(ref::norm(ref::toL(s))), 1.0, 1e-15) << "slerp stays on the unit sphere";
    }
}

// b stored with the other sign (a key read from a file, say): -b is the same rotation, and the
// shorter arc from a leads to it. Going to b itself would turn the long way round, by 2 pi minus
// the angle.
TEST(Unit, Task4_TakesTheShorterArc) {
    const Quat a = ref::toDouble(keyA()), b = ref::toDouble(ref::neg(keyB()));
    const L whole = ref::angleBetween(keyA(), keyB()); // 2.4 radians, as rotations
    for (double t : {0.25, 0.5, 0.75}) {
        const Quat s = slerp(a, b, t);
        EXPECT_NEAR(rotationDistance(a, ref::toL(s)), double(t * whole), 1e-14)
            << "at t = " << t << ": the long way round. q and -q are the same rotation: when "
            << "dot(a, b) < 0 interpolate to -b, the shortest path (§11.2.6)";
    }
    EXPECT_LT(signlessDistance(slerp(a, b, 1), keyB()), 1e-15);
}

// ---------------------------------------------------------------- Task 11.5: rigid motions

namespace {
// Two poses of a body whose centre (the pivot) is at (1, 0.5, 0) in its own coordinates.
const Vec3 kPivot(1, 0.5, 0);
RigidTransform poseA() {
    return {ref::toDouble(ref::quatAbout(LV(0, 0, 1), 0.3L)), {-4, -1, 0}};
}
RigidTransform poseB() {
    return {ref::toDouble(ref::quatAbout(LV(1, 1, 0), 2.5L)), {3, 1.5, -1}};
}
// Where pose m puts the body's point p, worked out by the reference.
LV place(const RigidTransform& m, const Vec3& p) {
    return ref::rotate(ref::toL(m.rotation), LV(p)) + LV(m.translation);
}
const char* kFixSlerpFirst = " (if Task 11.4's tests fail too, fix slerp first)";
} // namespace

TEST(Unit, Task5_StartsAndEndsAtTheKeys) {
    for (double t : {0.0, 1.0}) {
        const RigidTransform m = interpolate(poseA(), poseB(), t, kPivot);
        const RigidTransform& key = t == 0 ? poseA() : poseB();
        for (const Vec3& p : {Vec3(0), Vec3(1, 2, 3), kPivot})
            EXPECT_LT(double(glm::length(place(m, p) - place(key, p))), 1e-14)
                << "t = " << t << ": the motion must start at a and end at b" << kFixSlerpFirst;
    }
}

// Same rotation at both ends, so only the translation changes: by hand, halfway between
// (-4, -1, 0) and (3, 1.5, -1) is (-0.5, 0.25, -0.5), and the pivot makes no difference.
TEST(Unit, Task5_PureTranslationMovesInAStraightLine) {
    RigidTransform a = poseA(), b = poseA();
    b.translation = {3, 1.5, -1};
    const RigidTransform m = interpolate(a, b, 0.5, kPivot);
    EXPECT_LT(distance(m.translation, LV(-0.5, 0.25, -0.5)), 1e-15)
        << "with equal rotations the translation is interpolated linearly (§11.5)";
    EXPECT_LT(rotationDistance(m.rotation, ref::toL(a.rotation)), 1e-15) << kFixSlerpFirst;
}

// The pivot goes straight from where a puts it to where b puts it, at constant speed; the
// rotation is the slerp of the keys.
TEST(Unit, Task5_PivotTravelsInAStraightLine) {
    const LV from = place(poseA(), kPivot), to = place(poseB(), kPivot);
    for (double t : {0.2, 0.5, 0.8}) {
        const RigidTransform m = interpolate(poseA(), poseB(), t, kPivot);
        EXPECT_LT(double(glm::length(place(m, kPivot) - ((1 - L(t)) * from + L(t) * to))), 1e-14)
            << "at t = " << t << ": the pivot is off the straight line. Interpolating the "
            << "translations alone moves the body's origin in a straight line, not its pivot: "
            << "choose the translation that puts the pivot on the line (§11.5)";
        EXPECT_LT(rotationDistance(m.rotation, ref::slerp(ref::toL(poseA().rotation),
                                                          ref::toL(poseB().rotation), t)),
                  1e-14)
            << "the rotation at t is slerp(a.rotation, b.rotation, t)" << kFixSlerpFirst;
    }
}

// ---------------------------------------------------------------- Task 11.6: the arcball

namespace {
const Ball kBall{{400, 300}, 200}; // pixels, y up
}

TEST(Unit, Task6_CentreLandsOnTheNearPole) {
    EXPECT_LT(distance(arcballPoint({400, 300}, kBall), LV(0, 0, 1)), 1e-16)
        << "the centre of the ball is the point of the sphere nearest the viewer, (0, 0, 1)";
}

// By hand: 100 pixels right of the centre is half a radius: (0.5, 0, sqrt(0.75)); 120 up is
// 0.6 radii: (0, 0.6, 0.8).
TEST(Unit, Task6_InsidePointsLiftOntoTheSphere) {
    const char* why = "measure the mouse in radii from the ball's centre, (p - centre) / radius, "
                      "then z = sqrt(1 - x^2 - y^2) (§11.6)";
    EXPECT_LT(distance(arcballPoint({500, 300}, kBall), LV(0.5L, 0, std::sqrt(0.75L))), 2e-16)
        << why;
    EXPECT_LT(distance(arcballPoint({400, 420}, kBall), LV(0, 0.6L, 0.8L)), 2e-16) << why;
}

// By hand: (3, -4) radii from the centre is 5 radii out; the nearest rim point is (0.6, -0.8, 0).
TEST(Unit, Task6_OutsidePointsLandOnTheRim) {
    const Vec3 p = arcballPoint({400 + 600, 300 - 800}, kBall);
    EXPECT_LT(distance(p, LV(0.6L, -0.8L, 0)), 2e-16)
        << "outside the ball: the nearest point of the rim, (p / |p|, 0) with p in radii; "
           "got "
        << ref::str(p) << " (§11.6)";
}

// By hand: from the centre, a = (0, 0, 1), to half a radius right, b = (0.5, 0, sqrt(0.75)):
// the arc between them is 30 degrees; a x b = (0, 0.5, 0). The arcball turns by twice the arc,
// 60 degrees about +y: q = (cos 30, 0, sin 30, 0) = (a . b, a x b). The front of the ball moves
// right with the mouse.
TEST(Unit, Task6_DragTurnsByTwiceTheArc) {
    const Quat q = arcballRotation({400, 300}, {500, 300}, kBall);
    EXPECT_LT(quatDistance(q, {std::sqrt(0.75L), 0, 0.5L, 0}), 2e-16)
        << "Shoemake's arcball: q = (a . b, a x b), which turns by twice the angle between the "
           "sphere points; got "
        << ref::str(q) << " (§11.6)";
}

// q(p1, p2) q(p0, p1) = q(p0, p2): the rotation depends only on where the drag starts and
// ends, even when the path leaves the ball.
TEST(Unit, Task6_DragsComposeWhateverThePath) {
    const glm::dvec2 path[] = {{430, 260}, {520, 380}, {700, 450}, {350, 180}, {410, 330}};
    LQuat composed;
    for (size_t i = 0; i + 1 < std::size(path); ++i)
        composed = ref::product(ref::toL(arcballRotation(path[i], path[i + 1], kBall)), composed);
    const Quat direct = arcballRotation(path[0], path[std::size(path) - 1], kBall);
    EXPECT_LT(signlessDistance(direct, composed), 1e-15)
        << "successive drags must compose to the drag from the first point to the last: the "
           "rotation of each is (a . b, a x b) with a, b unit vectors on the sphere (§11.6)";
}

// ---------------------------------------------------------------- Task 11.7: renormalization

TEST(Unit, Task7_NormalizeDividesByTheLength) {
    const L n = std::sqrt(30.0L); // |(1, 2, 3, 4)|
    EXPECT_LT(quatDistance(normalize(Quat{1, 2, 3, 4}), {1 / n, 2 / n, 3 / n, 4 / n}), 3e-16);
    const QuatT<float> f = normalize(QuatT<float>{1, 2, 3, 4});
    EXPECT_LT(quatDistance({f.w, f.x, f.y, f.z}, {1 / n, 2 / n, 3 / n, 4 / n}), 2e-7);
}

TEST(Unit, Task7_OrthonormalizeLeavesARotationAlone) {
    for (const LQuat& q : ref::spreadRotations(50, 71)) {
        const Mat3 m(ref::matrixOf(q));
        EXPECT_LT(ref::maxDiff(orthonormalize(m), ref::toL(m)), 1e-15)
            << "a rotation matrix is already orthonormal: it should come back unchanged";
    }
}

// Rotations with every entry moved by up to 1e-3 (so their columns are about 1e-3 from
// orthonormal): the result is a rotation to rounding, and not far from the input.
TEST(Unit, Task7_OrthonormalizeRepairsANearlyOrthonormalMatrix) {
    const auto qs = ref::spreadRotations(60, 72);
    for (size_t i = 0; i + 1 < qs.size(); i += 2) {
        Mat3 m(ref::matrixOf(qs[i]));
        const LQuat& noise = qs[i + 1]; // deterministic wiggles in [-1, 1]
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r)
                m[c][r] += 1e-3 * double(std::sin(L(7 * c + 3 * r + 1) * (noise.x + 2)));
        const double before = ref::orthonormalityError(m);
        const Mat3 got = orthonormalize(m);
        EXPECT_LT(ref::orthonormalityError(got), 2e-15)
            << "the columns must come out unit and mutually perpendicular: normalizing each "
               "column is not enough, take out the parts along the others (Gram-Schmidt, "
               "§11.2.7)";
        EXPECT_NEAR(double(ref::determinant(ref::toL(got))), 1.0, 1e-14)
            << "determinant +1: a rotation, not a reflection";
        EXPECT_LT(ref::maxDiff(got, ref::toL(m)), 4 * before)
            << "the repaired matrix should be close to the input (within a few times its "
               "distance from orthonormal, "
            << before << ")";
    }
}

// ---------------------------------------------------------------- Images

namespace {
cg::Image render(const cg::Canvas& c) {
    return c.render(2.0f);
} // 300 x 100 pixels

// Five poses of the pose strip by the student's slerp, drawn through the reference's matrices.
cg::Image poseStripPicture(const LQuat& a, const LQuat& b, int poses) {
    std::vector<Mat3> rotations;
    for (int i = 0; i < poses; ++i)
        rotations.push_back(Mat3(ref::matrixOf(
            ref::toL(slerp(ref::toDouble(a), ref::toDouble(b), double(i) / (poses - 1))))));
    return render(pictures::poseStrip(rotations));
}
} // namespace

// From a slight tilt to a turn of 150 degrees the other way, the second key stored with w < 0:
// the five poses at t = 0, 1/4, 1/2, 3/4, 1.
TEST(Images, Task4_PoseStrip) {
    const LQuat a = ref::quatAbout(LV(1, 0, 0), 0.25L);
    const LQuat b = ref::neg(ref::quatAbout(LV(0.2L, 1, 0.3L), 2.6L));
    cg::testing::expectMatchesReference(
        "pose_strip", poseStripPicture(a, b, 5),
        "Compare output.png with reference.png: bricks that spin the long way round (each pose "
        "turned far from its neighbours) mean the shorter-arc flip is missing (§11.2.6); "
        "unevenly spaced poses mean the interpolation is not slerp.");
}

// A brick whose centre (the pivot, 2 units along its own x) travels in a straight line while it
// turns: seven poses between two keys, drawn over one another.
TEST(Images, Task5_RigidMotionTrail) {
    const Vec3 pivot(2, 0, 0);
    const RigidTransform a{ref::toDouble(ref::quatAbout(LV(0, 0, 1), 0.2L)), {-8, -1.2, 0}};
    const RigidTransform b{ref::toDouble(ref::quatAbout(LV(0, 1, 0.4L), 2.8L)), {6, 0.8, 0.5}};
    std::vector<Mat3> rotations;
    std::vector<Vec3> translations;
    for (int i = 0; i < 7; ++i) {
        const RigidTransform m = interpolate(a, b, i / 6.0, pivot);
        rotations.push_back(Mat3(ref::matrixOf(ref::toL(m.rotation))));
        translations.push_back(m.translation);
    }
    cg::testing::expectMatchesReference(
        "rigid_motion", render(pictures::motionTrail(rotations, translations, pivot)),
        "Compare output.png with reference.png: the bricks' centres should lie on a straight "
        "line; if they swing along a curve, the translation was interpolated without the "
        "pivot (§11.5).");
}
