// Lab 21-manipulators: the mathematics behind interaction techniques (book chapter 21,
// §21.3-21.5).
//
// Two fingers on a touch screen dragging a picture (the similarity that keeps both touched
// points under the fingers), a mouse turning an object through a virtual trackball and through
// an arcball (free, and constrained to an axis as Shoemake describes), and Unicam's camera
// controls (panning and dollying towards the point under the cursor, orbiting about a focus).
// You write them in manipulators.cpp; the given interactor (interactor.h) feeds them the
// events of a script or of a live window, the same way, and the driver draws the results.
//
// Conventions (every test depends on them):
//   - the mouse is in window pixels, (0, 0) the top left corner, x right, y DOWN, as a window
//     system reports it; a pixel's centre is at (x + 0.5, y + 0.5);
//   - ball points and view directions are in view coordinates: x right, y UP, z towards the
//     viewer (out of the screen), the camera looking down -z;
//   - touches are in mm on a sheet of paper, y up (cg/canvas.h), and angles turn x towards y;
//   - rotations are unit quaternions (glm::dquat; w first in its constructor, q * v rotates v).
//
// This header is given: read it, don't edit it.
#pragma once
#include "cg/camera.h"
#include "cg/error.h"
#include "cg/todo.h" // CG_TODO, in the starter

#include <cstddef>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

namespace manip {

using Vec2 = glm::dvec2;
using Vec3 = glm::dvec3;
using Quat = glm::dquat;

// ---------------------------------------------------------------- 21.1 two fingers

// The 2D similarity p -> scale R(angle) p + translation: a uniform scale, a rotation by angle
// (radians, x towards y) and a translation, in that order.
struct Similarity2 {
    double scale = 1;
    double angle = 0;    // radians
    Vec2 translation{0}; // mm
};

// The similarity applied to a point, and b followed by a (a o b). Given.
Vec2 apply(const Similarity2& s, const Vec2& p);
Similarity2 compose(const Similarity2& a, const Similarity2& b);

// Two start touches closer than this (mm) have no direction between them to follow: the
// picture is then only moved. It is far below any real finger (a finger is about 10 mm) and far
// above the rounding of a difference of two positions on the paper (1e-13 mm).
constexpr double kCoincidentTouchesMm = 1e-9;

// Task 21.1 (§21.3): the similarity that carries the touched points p1 and p2 (where the two
// fingers went down) to q1 and q2 (where they are now): apply(s, p1) = q1 and apply(s, p2) = q2.
// Its angle is the turn from p2 - p1 to q2 - q1, in (-pi, pi]; its scale their length ratio.
// When |p2 - p1| < kCoincidentTouchesMm, no scale or turn: the translation that carries the
// midpoint of p1 and p2 to that of q1 and q2. Throws cg::InputError when a point is not finite.
Similarity2 touchSimilarity(const Vec2& p1, const Vec2& p2, const Vec2& q1, const Vec2& q2);

// ---------------------------------------------------------------- 21.2-21.4 the ball

// The ball on the screen: a circle in window pixels (y down), the silhouette of the sphere the
// object is imagined inside.
struct Ball {
    Vec2 centre{0};    // pixels
    double radius = 1; // pixels, > 0
};

// Task 21.2 (§21.4.1): where the mouse lands on the unit sphere behind the ball, in view
// coordinates. With (x, y) = the mouse relative to the centre in units of the radius, y
// flipped to point up: inside the circle (x^2 + y^2 < 1) the point straight behind it on the
// front half (z = sqrt(1 - x^2 - y^2) >= 0); on or outside the circle the nearest point of the
// rim, (x, y, 0) / |(x, y)|. Always of unit length. Throws cg::InputError when the radius is
// not a positive finite number or the mouse is not finite.
Vec3 ballPoint(const Vec2& mouse, const Ball& ball);

// Task 21.2 (§21.4.1): the virtual trackball. A mouse move from `from` to `to` turns the
// sphere so that its point a = ballPoint(from) goes to b = ballPoint(to): about the unit axis
// along a x b, by the angle between a and b (atan2(|a x b|, a . b), which is accurate at every
// angle). No move (a = b): no rotation. Rim points exactly opposite (a = -b): half a turn
// about the view axis z. The driver applies one such rotation per mouse event.
Quat trackballRotation(const Vec2& from, const Vec2& to, const Ball& ball);

// Task 21.3 (§21.4.2): the arcball. The same move turns the sphere about the same axis by
// TWICE the angle between a and b: the quaternion (a . b, a x b), which is b a^-1 when a and b
// are taken as pure unit quaternions. Its rotations compose along a drag, move by move, to the
// rotation of the drag's first and last points alone: a closed drag ends where it started.
Quat arcballRotation(const Vec2& from, const Vec2& to, const Ball& ball);

// Task 21.4 (§21.4.2): Shoemake's constraint to an axis. The point of the great circle about
// `axis` (unit, view coordinates) nearest the sphere point p: p with its component along axis
// removed, made unit, and turned to the front (negated when its z < 0). A p along the axis has
// no nearest point: then (1, 0, 0) when axis is (0, 0, +-1), else (-axis.y, axis.x, 0) made
// unit. Throws cg::InputError when the axis is not of unit length (within 1e-6).
Vec3 constrainToAxis(const Vec3& p, const Vec3& axis);

// Task 21.4 (§21.4.2): which of `axes` a drag that starts at the sphere point p is held to:
// the one whose great circle passes nearest p (the smallest |p . axis|; the first of equals).
// Throws cg::InputError when axes is empty.
std::size_t nearestAxis(const Vec3& p, const std::vector<Vec3>& axes);

// Task 21.4 (§21.4.2): the arcball held to `axis`: as Task 21.3 with both sphere points first
// constrained to the axis, so the rotation is about +-axis only.
Quat constrainedArcballRotation(const Vec2& from, const Vec2& to, const Ball& ball,
                                const Vec3& axis);

// ---------------------------------------------------------------- 21.5-21.6 Unicam

// A camera (cg/camera.h: perspective, looking from position at target, `up` the world's up)
// seen in a window of width x height pixels.
struct View {
    cg::Camera camera;
    int width = 256, height = 256; // pixels
};

// Where a world point appears in the window (pixels, y down), and the distance in front of the
// camera (along its view direction) at which it lies. Given.
Vec2 project(const View& view, const Vec3& world, double* depth = nullptr);
// The world point at `depth` in front of the camera that appears at `pixel`. Given.
Vec3 unproject(const View& view, const Vec2& pixel, double depth);
// The camera's frame in world coordinates: unit right, up and forward (view direction). Given.
void cameraFrame(const cg::Camera& camera, Vec3& right, Vec3& up, Vec3& forward);

// Unicam's rates: a dolly by a drag up the whole window's height brings the camera e^2 (7.4)
// times nearer the grabbed point; an orbit by a drag across the window's width is a full turn
// about the up axis, and one down its height half a turn about the camera's right axis.
constexpr double kDollyPerHeight = 2.0;
// An orbit stops this far (radians, 1 degree) from looking straight along the up axis, where
// the camera's frame would be undefined.
constexpr double kPoleMarginRadians = 0.017453292519943295;

// Task 21.5 (§21.5.1): Unicam's pan. The camera (position and target together) moves parallel
// to its film plane so that the picture of the grabbed point moves by to - from (it stays
// under the cursor). Throws cg::InputError when the grabbed point is not in front of the
// camera (depth <= 0), where no motion of the film plane follows the cursor.
cg::Camera unicamPan(const View& view, const Vec3& grabbed, const Vec2& from, const Vec2& to);

// Task 21.5 (§21.5.1): Unicam's dolly. A drag up by dy = from.y - to.y pixels moves the camera
// along the line from the grabbed point through its position, so that its distance to the
// grabbed point is multiplied by exp(-kDollyPerHeight dy / height); the target moves with it,
// so the view direction and the grabbed point's picture do not change. A drag down backs away.
// Throws cg::InputError as unicamPan does.
cg::Camera unicamDolly(const View& view, const Vec3& grabbed, const Vec2& from, const Vec2& to);

// Task 21.6 (§21.5.2): Unicam's orbit about `focus`. With dx = to.x - from.x and
// dy = to.y - from.y (pixels, y down): first a turn by -2 pi dx / width about the world's up
// axis (camera.up, made unit) through focus, then by -pi dy / height about the camera's right
// axis (after the first turn) through focus, that second angle cut short so the view direction
// stays at least kPoleMarginRadians from +-up. Both turns carry position and target together
// (the camera turns rigidly, up stays the world's): focus keeps its place in the picture and
// its distance to the camera. Throws cg::InputError when focus is the camera's position.
cg::Camera unicamOrbit(const View& view, const Vec3& focus, const Vec2& from, const Vec2& to);

} // namespace manip
