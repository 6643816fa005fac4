// Lab 21-manipulators: what the tests share: the references (GLM's quaternion functions,
// glm::rotation and glm::angleAxis, which no one here wrote; Eigen's umeyama for the two-finger
// similarity; the tests' own ball point from its definition), comparisons, and the scripts.
#pragma once
#define GLM_ENABLE_EXPERIMENTAL // glm/gtx is GLM's "experimental" shelf; quaternion.hpp is stable
#include "cg/testing.h"
#include "interactor.h"
#include "manipulators.h"
#include "pictures.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtx/quaternion.hpp>
#include <gtest/gtest.h>
#include <sstream>
#include <string>

namespace mtest {

using manip::Ball;
using manip::Similarity2;
using manip::Quat;
using manip::Vec2;
using manip::Vec3;

// ---- the references -----------------------------------------------------------------------

// The ball point from manipulators.h's words: relative to the centre in radii, y flipped up;
// inside, onto the front of the sphere; on or outside, the nearest rim point.
inline Vec3 sphereBehind(const Vec2& mouse, const Ball& ball) {
    const Vec2 d = Vec2(mouse.x - ball.centre.x, ball.centre.y - mouse.y) / ball.radius;
    const double r = glm::length(d);
    if (r < 1) return {d.x, d.y, std::sqrt(std::max(0.0, 1 - r * r))};
    return {d.x / r, d.y / r, 0};
}

// The trackball's rotation as GLM computes the shortest turn taking one unit vector to another.
inline Quat glmTrackball(const Vec2& from, const Vec2& to, const Ball& ball) {
    return glm::rotation(sphereBehind(from, ball), sphereBehind(to, ball));
}
// The arcball's: the same turn twice.
inline Quat glmArcball(const Vec2& from, const Vec2& to, const Ball& ball) {
    const Quat q = glmTrackball(from, to, ball);
    return q * q;
}

// Eigen's umeyama on two pairs of points (eigen_reference_test.cpp): the similarity as the top
// two rows of its 3 x 3 homogeneous matrix.
struct Similarity2Reference {
    double m[2][3];
    Vec2 operator()(const Vec2& x) const {
        return {m[0][0] * x.x + m[0][1] * x.y + m[0][2], m[1][0] * x.x + m[1][1] * x.y + m[1][2]};
    }
    double scale() const { return std::sqrt(m[0][0] * m[1][1] - m[0][1] * m[1][0]); }
};
Similarity2Reference umeyama(const Vec2& p1, const Vec2& p2, const Vec2& q1, const Vec2& q2);

// ---- comparisons --------------------------------------------------------------------------

inline std::string str(const Quat& q) {
    std::ostringstream s;
    s.precision(12);
    s << "(w " << q.w << ", x " << q.x << ", y " << q.y << ", z " << q.z << ")";
    return s.str();
}
inline std::string str(const Vec3& v) {
    std::ostringstream s;
    s.precision(12);
    s << "(" << v.x << ", " << v.y << ", " << v.z << ")";
    return s.str();
}
inline std::string str(const Vec2& v) {
    std::ostringstream s;
    s.precision(12);
    s << "(" << v.x << ", " << v.y << ")";
    return s.str();
}
inline bool finite(const Quat& q) {
    return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}
inline double length(const Quat& q) {
    return std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
}
// The same rotation: q and -q are one rotation, so the nearer of the two.
inline double rotationDistance(const Quat& a, const Quat& b) {
    const Quat d = a - b, s = a + b;
    return std::min(length(d), length(s));
}
// The angle of the rotation q (unit), in radians, accurate near 0.
inline double angleOf(const Quat& q) {
    const double s = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
    return 2 * std::atan2(s, std::fabs(q.w));
}

inline ::testing::AssertionResult sameRotation(const Quat& got, const Quat& want, double tol) {
    if (finite(got) && std::fabs(length(got) - 1) <= tol && rotationDistance(got, want) <= tol)
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "got " << str(got) << " (length " << length(got)
                                         << "), want " << str(want) << " or its negative";
}
inline ::testing::AssertionResult near(const Vec3& got, const Vec3& want, double tol) {
    if (std::isfinite(got.x) && std::isfinite(got.y) && std::isfinite(got.z) &&
        glm::distance(got, want) <= tol)
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "got " << str(got) << ", want " << str(want);
}
inline ::testing::AssertionResult near(const Vec2& got, const Vec2& want, double tol) {
    if (std::isfinite(got.x) && std::isfinite(got.y) && glm::distance(got, want) <= tol)
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "got " << str(got) << ", want " << str(want);
}

using cg::testing::expectRefused; // InputError with one line, or "not implemented"

// ---- scripts ------------------------------------------------------------------------------

inline manip::Script dataScript(const std::string& name) {
    return manip::readScript(std::string(CG_LAB_DATA_DIR) + "/" + name);
}

// The object's orientation after the events, replayed by the interactor the window uses.
inline Quat replayed(manip::Script script) {
    manip::Interactor state(script);
    state.replay(script.events);
    return state.orientation();
}

// The ball of the default 256 x 256 window: centre (128, 128), radius 96.
inline Ball defaultBall() {
    return manip::emptyScript(manip::Tool::Arcball).ball;
}

constexpr const char* kPictureHint =
    "Compare output.png with reference.png (start on the left, end on the right). An object "
    "turned the wrong way up or down: y not flipped (Task 21.2, §21.4.1). Turned too little or "
    "too far: the angle (trackball: once, arcball: twice; Tasks 21.2-21.3, §21.4.1-21.4.2). "
    "Tilted off the held axis: the constraint (Task 21.4). A card that does not turn or grow "
    "with the fingers: Task 21.1 (§21.3). A view that slides or swings the wrong way: Tasks "
    "21.5-21.6 (§21.5).";

} // namespace mtest
