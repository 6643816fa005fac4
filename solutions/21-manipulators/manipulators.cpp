// Lab 21-manipulators: your file. Book chapter 21, "Interaction Techniques" (§21.3-21.5).
//
// Tasks, in order (handouts/21-manipulators.md has the details and the pictures):
//   21.1 touchSimilarity             two fingers: the similarity that keeps both under them
//   21.2 ballPoint, trackballRotation   the virtual trackball, one mouse move at a time
//   21.3 arcballRotation             the arcball: twice the angle, and no drift
//   21.4 constrainToAxis, nearestAxis, constrainedArcballRotation
//                                    the arcball held to an axis (Shoemake)
//   21.5 unicamPan, unicamDolly      Unicam's translations towards the point under the cursor
//   21.6 unicamOrbit                 Unicam's rotation about a focus
//
// manipulators.h says exactly what each returns. GLM has what you need: glm::dot, glm::cross,
// glm::length, glm::normalize, glm::angleAxis (radians, unit axis) and quaternion products.
// Each CG_TODO throws "not implemented" until you replace it with your code.
#include "manipulators.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <string>

namespace manip {

// Task 21.1 (§21.3): the touched points as complex numbers: q2 - q1 = z (p2 - p1) gives the
// turn and the scale together as z, and the translation then follows from q1 = z p1 + t.
Similarity2 touchSimilarity(const Vec2& p1, const Vec2& p2, const Vec2& q1, const Vec2& q2) {
    for (const Vec2& v : {p1, p2, q1, q2})
        if (!std::isfinite(v.x) || !std::isfinite(v.y))
            throw cg::InputError("touchSimilarity: a touch is not a finite point");
    const Vec2 d = p2 - p1, e = q2 - q1;
    Similarity2 s;
    if (glm::length(d) < kCoincidentTouchesMm) {
        s.translation = (q1 + q2) / 2.0 - (p1 + p2) / 2.0;
        return s;
    }
    const double n = glm::dot(d, d);
    const Vec2 z((e.x * d.x + e.y * d.y) / n, (e.y * d.x - e.x * d.y) / n); // e / d
    s.scale = glm::length(z);
    s.angle = std::atan2(z.y, z.x);
    s.translation = q1 - Vec2(z.x * p1.x - z.y * p1.y, z.y * p1.x + z.x * p1.y);
    return s;
}

// Task 21.2 (§21.4.1): from pixels to the sphere: centre, scale by the radius, flip y, then up
// onto the sphere or out to the rim.
Vec3 ballPoint(const Vec2& mouse, const Ball& ball) {
    if (!(ball.radius > 0) || !std::isfinite(ball.radius))
        throw cg::InputError("ballPoint: the ball's radius must be a positive finite number of "
                             "pixels, not " + std::to_string(ball.radius));
    if (!std::isfinite(mouse.x) || !std::isfinite(mouse.y)) throw cg::InputError("ballPoint: the mouse is not a finite point");
    const double x = (mouse.x - ball.centre.x) / ball.radius;
    const double y = (ball.centre.y - mouse.y) / ball.radius; // window y runs down
    const double r2 = x * x + y * y;
    if (r2 < 1) return {x, y, std::sqrt(1 - r2)};
    const double r = std::sqrt(r2);
    return {x / r, y / r, 0};
}

// Task 21.2 (§21.4.1): the angle between the two sphere points, about their normal.
Quat trackballRotation(const Vec2& from, const Vec2& to, const Ball& ball) {
    const Vec3 a = ballPoint(from, ball), b = ballPoint(to, ball);
    const Vec3 n = glm::cross(a, b);
    const double s = glm::length(n), c = glm::dot(a, b);
    if (s == 0) return c > 0 ? Quat(1, 0, 0, 0) : glm::angleAxis(M_PI, Vec3(0, 0, 1));
    return glm::angleAxis(std::atan2(s, c), n / s);
}

// Task 21.3 (§21.4.2): b a^-1 of the two sphere points, written out.
Quat arcballRotation(const Vec2& from, const Vec2& to, const Ball& ball) {
    const Vec3 a = ballPoint(from, ball), b = ballPoint(to, ball);
    const Vec3 n = glm::cross(a, b);
    return Quat(glm::dot(a, b), n.x, n.y, n.z);
}

// Task 21.4 (§21.4.2): project onto the plane through the centre perpendicular to the axis.
Vec3 constrainToAxis(const Vec3& p, const Vec3& axis) {
    if (!(std::fabs(glm::length(axis) - 1) <= 1e-6))
        throw cg::InputError("constrainToAxis: the axis must be of unit length");
    Vec3 v = p - glm::dot(p, axis) * axis;
    const double n = glm::length(v);
    if (n > 0) {
        v /= n;
        return v.z < 0 ? -v : v;
    }
    if (axis.x == 0 && axis.y == 0) return {1, 0, 0};
    return glm::normalize(Vec3(-axis.y, axis.x, 0));
}

// Task 21.4 (§21.4.2): the circle nearest p is the one whose axis is most nearly at right
// angles to p.
std::size_t nearestAxis(const Vec3& p, const std::vector<Vec3>& axes) {
    if (axes.empty()) throw cg::InputError("nearestAxis: no axes to choose from");
    std::size_t best = 0;
    for (std::size_t i = 1; i < axes.size(); ++i)
        if (std::fabs(glm::dot(p, axes[i])) < std::fabs(glm::dot(p, axes[best]))) best = i;
    return best;
}

// Task 21.4 (§21.4.2): the arcball's quaternion of the two constrained points.
Quat constrainedArcballRotation(const Vec2& from, const Vec2& to, const Ball& ball,
                                const Vec3& axis) {
    const Vec3 a = constrainToAxis(ballPoint(from, ball), axis);
    const Vec3 b = constrainToAxis(ballPoint(to, ball), axis);
    const Vec3 n = glm::cross(a, b);
    return Quat(glm::dot(a, b), n.x, n.y, n.z);
}

// Task 21.5 (§21.5.1): one pixel at the grabbed point's depth is h / height world units, h the
// view window's height there; the camera moves against the cursor's motion.
cg::Camera unicamPan(const View& view, const Vec3& grabbed, const Vec2& from, const Vec2& to) {
    double depth = 0;
    project(view, grabbed, &depth);
    if (!(depth > 0))
        throw cg::InputError("unicamPan: the grabbed point is not in front of the camera");
    Vec3 side, rise, ahead; // the camera's right, up and forward
    cameraFrame(view.camera, side, rise, ahead);
    const double pixel = depth * view.camera.viewWindowHeight() / view.height; // world units
    const Vec2 d = to - from;
    const Vec3 move = pixel * (d.x * side - d.y * rise); // the cursor's motion at that depth
    cg::Camera c = view.camera;
    c.position -= move;
    c.target -= move;
    return c;
}

// Task 21.5 (§21.5.1): scale the offset from the grabbed point; the target keeps its offset
// from the camera.
cg::Camera unicamDolly(const View& view, const Vec3& grabbed, const Vec2& from, const Vec2& to) {
    double depth = 0;
    project(view, grabbed, &depth);
    if (!(depth > 0))
        throw cg::InputError("unicamDolly: the grabbed point is not in front of the camera");
    const double f = std::exp(-kDollyPerHeight * (from.y - to.y) / view.height);
    cg::Camera c = view.camera;
    c.position = grabbed + f * (view.camera.position - grabbed);
    c.target = view.camera.target + (c.position - view.camera.position);
    return c;
}

// Task 21.6 (§21.5.2): two turns about lines through the focus, the second one limited by how
// far the view direction is from the poles.
cg::Camera unicamOrbit(const View& view, const Vec3& focus, const Vec2& from, const Vec2& to) {
    if (view.camera.position == focus)
        throw cg::InputError("unicamOrbit: the focus is the camera's own position");
    const Vec3 up = glm::normalize(view.camera.up);
    const Vec2 d = to - from;
    cg::Camera c = view.camera;
    const Quat yaw = glm::angleAxis(-2 * M_PI * d.x / view.width, up);
    c.position = focus + yaw * (c.position - focus);
    c.target = focus + yaw * (c.target - focus);
    Vec3 right, camUp, forward;
    cameraFrame(c, right, camUp, forward);
    // Turning about right by +theta lifts the view direction towards up by theta: its angle
    // from up, polar, becomes polar - theta, which must stay inside the margins.
    const double polar = std::acos(std::clamp(glm::dot(forward, up), -1.0, 1.0));
    const double theta = std::clamp(-M_PI * d.y / view.height,
                                    polar - (M_PI - kPoleMarginRadians), polar - kPoleMarginRadians);
    const Quat tilt = glm::angleAxis(theta, right);
    c.position = focus + tilt * (c.position - focus);
    c.target = focus + tilt * (c.target - focus);
    return c;
}

} // namespace manip
