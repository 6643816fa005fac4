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
    CG_TODO("Task 21.1: the turn, scale and move that carry p1, p2 to q1, q2");
}

// Task 21.2 (§21.4.1): from pixels to the sphere: centre, scale by the radius, flip y, then up
// onto the sphere or out to the rim.
Vec3 ballPoint(const Vec2& mouse, const Ball& ball) {
    CG_TODO("Task 21.2: the mouse onto the unit sphere behind the ball (y flipped)");
}

// Task 21.2 (§21.4.1): the angle between the two sphere points, about their normal.
Quat trackballRotation(const Vec2& from, const Vec2& to, const Ball& ball) {
    CG_TODO("Task 21.2: the rotation by the angle between the two sphere points");
}

// Task 21.3 (§21.4.2): b a^-1 of the two sphere points, written out.
Quat arcballRotation(const Vec2& from, const Vec2& to, const Ball& ball) {
    CG_TODO("Task 21.3: the quaternion (a . b, a x b) of the two sphere points");
}

// Task 21.4 (§21.4.2): project onto the plane through the centre perpendicular to the axis.
Vec3 constrainToAxis(const Vec3& p, const Vec3& axis) {
    CG_TODO("Task 21.4: the nearest point of the axis's great circle, on the front");
}

// Task 21.4 (§21.4.2): the circle nearest p is the one whose axis is most nearly at right
// angles to p.
std::size_t nearestAxis(const Vec3& p, const std::vector<Vec3>& axes) {
    CG_TODO("Task 21.4: the axis whose circle passes nearest p");
}

// Task 21.4 (§21.4.2): the arcball's quaternion of the two constrained points.
Quat constrainedArcballRotation(const Vec2& from, const Vec2& to, const Ball& ball,
                                const Vec3& axis) {
    CG_TODO("Task 21.4: the arcball of the two constrained points");
}

// Task 21.5 (§21.5.1): one pixel at the grabbed point's depth is h / height world units, h the
// view window's height there; the camera moves against the cursor's motion.
cg::Camera unicamPan(const View& view, const Vec3& grabbed, const Vec2& from, const Vec2& to) {
    CG_TODO("Task 21.5: move the camera with its film plane so the point follows the cursor");
}

// Task 21.5 (§21.5.1): scale the offset from the grabbed point; the target keeps its offset
// from the camera.
cg::Camera unicamDolly(const View& view, const Vec3& grabbed, const Vec2& from, const Vec2& to) {
    CG_TODO("Task 21.5: scale the distance to the grabbed point by exp(-2 dy / height)");
}

// Task 21.6 (§21.5.2): two turns about lines through the focus, the second one limited by how
// far the view direction is from the poles.
cg::Camera unicamOrbit(const View& view, const Vec3& focus, const Vec2& from, const Vec2& to) {
    CG_TODO("Task 21.6: turn the camera about the up axis, then its right axis, through focus");
}

} // namespace manip
