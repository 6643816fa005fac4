// Lab 11-rotations at the edges of its domain (handouts/README.md: angles near 0 and near pi, gimbal lock,
// nearly antipodal quaternions, drift after 10^6 compositions). Each test names the failure it
// guards against and prints what it measured ("measured: ..."), the figures the handout quotes.
// Expected values are worked out by hand or by the long-double references of reference.h.
#include "reference.h"
#include "rotations.h"
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <limits>
#include <vector>

using namespace rotations;
using ref::L;
using ref::LM;
using ref::LQuat;
using ref::LV;

namespace {

bool finite(const Quat& q) {
    return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}
bool finite(const Vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
double distance(const Vec3& a, const LV& b) {
    return double(glm::length(LV(a) - b));
}

// Oblique axes, so that no coordinate is special.
const LV kAxes[] = {glm::normalize(LV(1, 2, 3)), glm::normalize(LV(-0.3L, 0.8L, 0.1L)),
                    glm::normalize(LV(0.6L, -0.1L, -0.9L))};

void measured(const char* what, double value, const char* bound) {
    std::printf("measured: %s %.2g (bound %s)\n", what, value, bound);
}

} // namespace

// ---------------------------------------------------------------- Task 11.1: gimbal lock

namespace {
// Rz(yaw) P Rx(roll), P the pitch of +-90 degrees with its cosines exactly 0 (a rig whose pitch
// joint stops at its end): the bottom row of the product is then (-+1, 0, 0) exactly, and
// atan2(R21, R22) and atan2(R10, R00) become atan2(0, 0): no information at all about roll and
// yaw, although roll - yaw (or roll + yaw) is still fully there in the other entries.
Mat3 lockedMatrix(L roll, int sign, L yaw) {
    LM pitch(0);
    pitch[0][2] = -sign; // column x: (0, 0, -+1)
    pitch[1][1] = 1;     // column y: (0, 1, 0)
    pitch[2][0] = sign;  // column z: (+-1, 0, 0)
    return Mat3(ref::rotationAbout(LV(0, 0, 1), yaw) * pitch *
                ref::rotationAbout(LV(1, 0, 0), roll));
}

// The angles must reproduce the matrix they came from to rounding, with pitch at the lock.
double worstLockedReproduction(int sign) {
    double worst = 0;
    for (L roll : {0.3L, -2.0L, 1.2L, 0.0L})
        for (L yaw : {0.5L, -1.0L, 2.8L, 0.0L}) {
            const Mat3 m = lockedMatrix(roll, sign, yaw);
            const EulerAngles e = eulerFromMatrix(m);
            EXPECT_TRUE(std::isfinite(e.roll) && std::isfinite(e.pitch) && std::isfinite(e.yaw))
                << "NaN angles at gimbal lock";
            EXPECT_NEAR(e.pitch, sign * M_PI / 2, 1e-12) << "pitch is at the lock exactly";
            EXPECT_LE(std::fabs(e.roll), M_PI);
            EXPECT_LE(std::fabs(e.yaw), M_PI);
            const double d = ref::maxDiff(ref::euler(e.roll, e.pitch, e.yaw), ref::toL(m));
            EXPECT_LT(d, 2e-15)
                << "gimbal lock (pitch " << (sign > 0 ? "+" : "-") << "90): roll " << double(roll)
                << ", yaw " << double(yaw) << " came back as roll " << e.roll << ", yaw " << e.yaw
                << ", which do not reproduce the matrix. There cos(pitch) = 0 and the entries "
                << "you divide or atan2 are 0: find roll first, then undo it and read yaw from "
                << "the entries that remain (§11.2.2)";
            worst = std::max(worst, d);
        }
    return worst;
}
} // namespace

// Guards against: gimbal lock, pitch exactly +90 degrees: independent atan2's of entries that
// are exactly 0 give angles that do not reproduce the matrix.
TEST(Extremes, Task1_GimbalLockPitchUpStillReproducesTheMatrix) {
    measured("pitch +90: worst |R(angles) - R|", worstLockedReproduction(+1), "2e-15");
}

// Guards against: the same at pitch exactly -90 degrees, where roll + yaw is what is left.
TEST(Extremes, Task1_GimbalLockPitchDownStillReproducesTheMatrix) {
    measured("pitch -90: worst |R(angles) - R|", worstLockedReproduction(-1), "2e-15");
}

// Guards against: pitch from asin(-R20), which loses half its digits near +-90 degrees (asin's
// slope is infinite at 1), and a threshold on cos(pitch) that calls "nearly locked" locked.
// Pitch 1e-6, 1e-9 and 1e-12 from the lock, the matrix computed in double as a program would.
TEST(Extremes, Task1_NearGimbalLockStillReproducesTheMatrix) {
    double worst = 0;
    for (double gap : {1e-6, 1e-9, 1e-12})
        for (int sign : {1, -1})
            for (double roll : {0.3, -2.0})
                for (double yaw : {0.5, 2.8}) {
                    const double pitch = sign * (M_PI / 2 - gap);
                    const Mat3 m = Mat3(ref::rotationAbout(LV(0, 0, 1), yaw)) *
                                   Mat3(ref::rotationAbout(LV(0, 1, 0), pitch)) *
                                   Mat3(ref::rotationAbout(LV(1, 0, 0), roll));
                    const EulerAngles e = eulerFromMatrix(m);
                    const double d = ref::maxDiff(ref::euler(e.roll, e.pitch, e.yaw), ref::toL(m));
                    EXPECT_LT(d, 2e-15)
                        << "pitch " << gap << " from " << (sign > 0 ? "+" : "-") << "90: the "
                        << "angles reproduce the matrix only to " << d << ". Take pitch from "
                        << "atan2(-R20, sqrt(R00^2 + R10^2)), not asin, and no threshold: find "
                        << "roll, undo it, read yaw (§11.2.2)";
                    worst = std::max(worst, d);
                }
    measured("near lock: worst |R(angles) - R|", worst, "2e-15");
}

// ---------------------------------------------------------------- Task 11.2: near 0 and pi

// Guards against: the angle from acos((trace - 1) / 2). Near 0 the cosine is 1 - 5e-15 and acos
// recovers only two digits of a 1e-7 angle (at 1e-8 none: the cosine rounds to 1). atan2 of the
// antisymmetric part's length against trace - 1 keeps them all.
TEST(Extremes, Task2_AngleNearZeroKeepsItsDigits) {
    double worstAngle = 0, worstAxis = 0;
    for (const LV& a : kAxes)
        for (L angle : {1e-7L, 1e-10L}) {
            const AxisAngle got = axisAngleFromMatrix(Mat3(ref::rotationAbout(a, angle)));
            const double rel = double(std::fabs(got.angle - angle) / angle);
            const double axis = double(glm::length(LV(got.axis) - a));
            EXPECT_LT(rel, 1e-10)
                << "angle " << double(angle) << " came back as " << got.angle << ": acos of "
                << "(trace - 1) / 2 loses the digits of small angles; use atan2(|v|, trace - 1) "
                << "with v the antisymmetric part (§11.2.4, §11.2.7)";
            EXPECT_LT(axis, 1e-9) << "the axis of a small rotation is v / |v|, still well defined";
            worstAngle = std::max(worstAngle, rel);
            worstAxis = std::max(worstAxis, axis);
        }
    measured("angle 1e-7 and 1e-10: worst relative angle error", worstAngle, "1e-10");
    measured("angle 1e-7 and 1e-10: worst axis error", worstAxis, "1e-9");
}

// Guards against: the axis from the antisymmetric part near pi, where it is 2 sin(angle) axis
// = 2e-6 axis built from entries of size 1, each rounded by 1e-16: the axis keeps only 10
// digits, and at pi itself none. The symmetric part (r + r^T)/2 - cos I = (1 - cos) a a^T keeps
// them all.
TEST(Extremes, Task2_AxisNearPiComesFromTheSymmetricPart) {
    double worstAngle = 0, worstAxis = 0;
    for (const LV& a : kAxes) {
        const L angle = ref::kPi - 1e-6L;
        const AxisAngle got = axisAngleFromMatrix(Mat3(ref::rotationAbout(a, angle)));
        ASSERT_TRUE(finite(got.axis) && std::isfinite(got.angle)) << "NaN near pi";
        const double ang = double(std::fabs(got.angle - angle));
        const double axis = double(glm::length(LV(got.axis) - a));
        EXPECT_LT(ang, 1e-14) << "angle pi - 1e-6 (§11.2.4)";
        EXPECT_LT(axis, 1e-13)
            << "near pi the axis from the antisymmetric part v / |v| keeps only about 10 digits "
            << "(error " << axis << "): take it from the largest column of the symmetric part "
            << "(r + r^T)/2 - cos(angle) I = (1 - cos) a a^T, with the sign of v (§11.2.7)";
        worstAngle = std::max(worstAngle, ang);
        worstAxis = std::max(worstAxis, axis);
    }
    measured("angle pi - 1e-6: worst angle error", worstAngle, "1e-14");
    measured("angle pi - 1e-6: worst axis error", worstAxis, "1e-13");
}

// Guards against: 0 / 0 at a half turn. The matrix 2 a a^T - I is symmetric: its antisymmetric
// part is exactly 0 and v / |v| is NaN. Either axis, a or -a, is right.
TEST(Extremes, Task2_HalfTurnExactly) {
    double worst = 0;
    for (const LV& a : kAxes) {
        Mat3 m;
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r)
                m[c][r] = double(c == r ? 2 * a[c] * a[c] - 1 : 2 * a[c] * a[r]);
        ASSERT_EQ(m[1][0], m[0][1]) << "test set-up: the half turn's matrix is symmetric";
        const AxisAngle got = axisAngleFromMatrix(m);
        ASSERT_TRUE(finite(got.axis) && std::isfinite(got.angle))
            << "NaN at a half turn: the antisymmetric part is exactly 0 there; take the axis "
               "from the symmetric part (§11.2.7)";
        EXPECT_NEAR(got.angle, M_PI, 1e-15);
        const double axis =
            std::min(double(glm::length(LV(got.axis) - a)), double(glm::length(LV(got.axis) + a)));
        EXPECT_LT(axis, 1e-15) << "the axis of a half turn, up to sign";
        worst = std::max(worst, axis);
    }
    measured("angle pi exactly: worst axis error (either sign)", worst, "1e-15");
}

// ---------------------------------------------------------------- Task 11.3: half turns

// Guards against: w = sqrt(1 + trace) / 2 first and the rest divided by 4w. At a half turn w is
// 0 (NaN), and 1e-9 short of one 1 + trace is 1e-18, below the rounding of trace itself.
TEST(Extremes, Task3_QuaternionOfAHalfTurn) {
    double worst = 0;
    for (const LV& a : kAxes)
        for (L gap : {0.0L, 1e-9L}) {
            LQuat want = ref::quatAbout(a, ref::kPi - gap);
            const Quat got = quatFromMatrix(Mat3(ref::rotationAbout(a, ref::kPi - gap)));
            ASSERT_TRUE(finite(got)) << "NaN at a half turn: w is 0 there, so do not divide by "
                                        "it; start from the largest of w, x, y, z (§11.2.7)";
            const LQuat d{got.w - want.w, got.x - want.x, got.y - want.y, got.z - want.z};
            const LQuat e{got.w + want.w, got.x + want.x, got.y + want.y, got.z + want.z};
            const double err = double(std::min(ref::norm(d), ref::norm(e)));
            EXPECT_LT(err, 1e-14)
                << "a turn by pi - " << double(gap) << ": the quaternion is off by " << err
                << ". Near a half turn w is tiny: take the largest of w, x, y, z from the "
                << "diagonal and divide the others by it (§11.2.7)";
            worst = std::max(worst, err);
        }
    measured("half turn and pi - 1e-9: worst quaternion error", worst, "1e-14");
}

// ---------------------------------------------------------------- Task 11.4: antipodal keys

// Guards against: 0 / 0 in slerp. b = -a is the same rotation as a; so is -(a turned by 1e-9
// or 1e-12 radians) nearly. After the shorter-arc flip the keys are (nearly) equal, sin(angle)
// is 0, and acos(dot) of a dot that rounds to 1 is exactly 0.
TEST(Extremes, Task4_NearlyAntipodalKeysGiveNoNaN) {
    const LQuat a = ref::quatAbout(LV(0.3L, -0.5L, 0.8L), 0.7L);
    double worstNorm = 0;
    for (L turn : {0.0L, 1e-12L, 1e-9L}) {
        const LQuat b = ref::neg(ref::product(a, ref::quatAbout(LV(1, 1, 0), turn)));
        for (double t : {0.0, 0.3, 0.5, 1.0}) {
            const Quat s = slerp(ref::toDouble(a), ref::toDouble(b), t);
            ASSERT_TRUE(finite(s))
                << "slerp of nearly antipodal keys (dot = -1 + " << double(turn * turn / 8)
                << ") gave NaN at t = " << t << ": after flipping b the keys are nearly equal, "
                << "sin(angle) is 0; fall back to a normalized lerp there (§11.2.6)";
            const double n = std::fabs(double(ref::norm(ref::toL(s))) - 1);
            EXPECT_LT(n, 1e-15) << "a unit quaternion";
            EXPECT_LT(double(ref::angleBetween(ref::toL(s), a)), double(t * turn) + 1e-15)
                << "the shortest path from a to (nearly) -a is (nearly) no turn at all";
            worstNorm = std::max(worstNorm, n);
        }
    }
    measured("nearly antipodal keys: worst | |q| - 1 |", worstNorm, "1e-15");
}

// Guards against: the same 0 / 0 with keys that are equal, as two key frames often are.
TEST(Extremes, Task4_EqualKeysGiveNoNaN) {
    const Quat a = ref::toDouble(ref::quatAbout(LV(-1, 2, 0.5L), 2.0L));
    for (double t : {0.0, 0.5, 1.0}) {
        const Quat s = slerp(a, a, t);
        ASSERT_TRUE(finite(s)) << "slerp(a, a, t) gave NaN: the angle between the keys is 0";
        EXPECT_LT(double(ref::angleBetween(ref::toL(s), ref::toL(a))), 1e-15);
    }
}

// ---------------------------------------------------------------- Task 11.6: the arcball

// Guards against: NaN from a drag of length zero (a click) and from normalizing a zero-length
// axis a x b: the rotation of a click is the identity.
TEST(Extremes, Task6_ZeroLengthDragIsTheIdentity) {
    const Ball ball{{400, 300}, 200};
    for (glm::dvec2 p : {glm::dvec2(400, 300), glm::dvec2(471, 233), glm::dvec2(600, 300),
                         glm::dvec2(1400, -900)}) {
        const Quat q = arcballRotation(p, p, ball);
        ASSERT_TRUE(finite(q)) << "a click (from == to) gave NaN; a x b is 0 there";
        EXPECT_LT(double(ref::rotationAngle(ref::toL(q))), 1e-15) << "a click turns nothing";
        EXPECT_NEAR(double(ref::norm(ref::toL(q))), 1.0, 1e-15);
    }
}

// Guards against: sqrt(1 - x^2 - y^2) of a negative rounding error on the rim, and points far
// outside the ball (a drag that leaves the window) not landing on the rim. 360 points exactly
// one radius out, where x^2 + y^2 is 1 only up to rounding, and points 1e6 and 1e100 radii out.
TEST(Extremes, Task6_RimAndFarOutsideStayOnTheSphere) {
    const Ball ball{{400, 300}, 200};
    double worst = 0;
    for (int k = 0; k < 360; ++k) {
        const double phi = k * M_PI / 180;
        const Vec3 p = arcballPoint(
            ball.centre + ball.radius * glm::dvec2(std::cos(phi), std::sin(phi)), ball);
        ASSERT_TRUE(finite(p)) << "NaN on the rim at " << k << " degrees: x^2 + y^2 can exceed "
                               << "1 by rounding there, and sqrt(1 - x^2 - y^2) of it is NaN";
        const double n = std::fabs(double(glm::length(LV(p))) - 1);
        EXPECT_LT(n, 1e-15) << "a unit vector";
        EXPECT_LT(std::fabs(p.z), 3e-8) << "on the rim z is 0 (to the square root of rounding)";
        worst = std::max(worst, n);
    }
    for (double far : {1e6, 1e100}) {
        const Vec3 p = arcballPoint(ball.centre + far * ball.radius * glm::dvec2(0.6, -0.8), ball);
        ASSERT_TRUE(finite(p)) << far << " radii out";
        EXPECT_LT(distance(p, LV(0.6L, -0.8L, 0)), 1e-15)
            << far << " radii out: the nearest point of the rim, (p / |p|, 0) (§11.6)";
    }
    measured("rim: worst | |p| - 1 |", worst, "1e-15");
}

// ---------------------------------------------------------------- Task 11.7: drift

namespace {

constexpr long kSteps = 1000000;

// The small rotation composed a million times: 1e-3 radians about (1, 2, 3), rounded to T.
template <typename T> Mat3T<T> smallStepMatrix() {
    return Mat3T<T>(Mat3(ref::rotationAbout(LV(1, 2, 3), 1e-3L)));
}
template <typename T> QuatT<T> smallStepQuat() {
    const LQuat q = ref::quatAbout(LV(1, 2, 3), 1e-3L);
    return {T(q.w), T(q.x), T(q.y), T(q.z)};
}

// The test's own Hamilton product in T (reference.h; not the student's multiply: Task 11.3 is
// graded apart).
template <typename T> QuatT<T> hamilton(const QuatT<T>& a, const QuatT<T>& b) {
    return ref::productIn(a, b);
}
template <typename T> double unitError(const QuatT<T>& q) {
    const L n2 = L(q.w) * q.w + L(q.x) * q.x + L(q.y) * q.y + L(q.z) * q.z;
    return double(std::fabs(std::sqrt(n2) - 1));
}

struct Drift {
    double without = 0; // after kSteps compositions, never renormalized
    double with = 0;    // the worst over the kSteps, renormalized after every composition
};

template <typename T> Drift matrixDrift() {
    const Mat3T<T> step = smallStepMatrix<T>();
    Mat3T<T> raw(T(1)), kept(T(1));
    Drift d;
    for (long i = 0; i < kSteps; ++i) {
        raw = step * raw;
        kept = orthonormalize(step * kept);
        d.with = std::max(d.with, ref::orthonormalityError(kept));
    }
    d.without = ref::orthonormalityError(raw);
    return d;
}

template <typename T> Drift quatDrift() {
    const QuatT<T> step = smallStepQuat<T>();
    QuatT<T> raw, kept;
    Drift d;
    for (long i = 0; i < kSteps; ++i) {
        raw = hamilton(step, raw);
        kept = normalize(hamilton(step, kept));
        d.with = std::max(d.with, unitError(kept));
    }
    d.without = unitError(raw);
    return d;
}

template <typename T> const char* name() {
    return sizeof(T) == 4 ? "float" : "double";
}

} // namespace

// Guards against: trusting a product of a million rotation matrices to be a rotation. Without
// renormalization the columns drift from orthonormal by a growing multiple of the unit
// roundoff; orthonormalizing after every composition holds the worst over the run to a few
// units in the last place (bound: 16 eps of the precision).
TEST(Extremes, Task7_MatrixDriftAfterAMillionCompositions) {
    auto check = [](auto tag) {
        using T = decltype(tag);
        const Drift d = matrixDrift<T>();
        const double eps = std::numeric_limits<T>::epsilon();
        ASSERT_GT(d.without, 1000 * eps)
            << "test set-up: without renormalization the " << name<T>() << " product should "
            << "have drifted (it drifts to about 1e4 eps)";
        EXPECT_LT(d.with, 16 * eps)
            << name<T>() << ": renormalized after every composition, the matrix still drifted "
            << d.with << " from orthonormal (" << d.with / eps << " eps): the columns must come "
            << "out unit and perpendicular, Gram-Schmidt (§11.2.7)";
        std::printf("measured: %s matrix, 1e6 compositions: max|R^T R - I| without "
                    "renormalization %.2g (%.3g eps), renormalized every step %.2g (%.3g eps; "
                    "bound 16 eps)\n",
                    name<T>(), d.without, d.without / eps, d.with, d.with / eps);
    };
    check(float{});
    check(double{});
}

// Guards against: the same for quaternions, whose length drifts from 1 (and a quaternion of
// length 1.003 scales what it rotates by 1.006).
TEST(Extremes, Task7_QuaternionDriftAfterAMillionProducts) {
    auto check = [](auto tag) {
        using T = decltype(tag);
        const Drift d = quatDrift<T>();
        const double eps = std::numeric_limits<T>::epsilon();
        ASSERT_GT(d.without, 1000 * eps)
            << "test set-up: without renormalization the " << name<T>() << " quaternion should "
            << "have drifted";
        EXPECT_LT(d.with, 4 * eps)
            << name<T>() << ": renormalized after every product, |q| still drifted " << d.with
            << " from 1 (" << d.with / eps << " eps): divide by the length (§11.2.7)";
        std::printf("measured: %s quaternion, 1e6 products: | |q| - 1 | without "
                    "renormalization %.2g (%.3g eps), renormalized every step %.2g (%.3g eps; "
                    "bound 4 eps)\n",
                    name<T>(), d.without, d.without / eps, d.with, d.with / eps);
    };
    check(float{});
    check(double{});
}
