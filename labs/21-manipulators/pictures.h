// Lab 21-manipulators: the pictures (given): the object the mouse turns, as the camera sees it
// (cg/mesh.h draws it), with the ball and the mouse's trail over it; the card the fingers move,
// on paper (cg/canvas.h); and the strips the handout and the tests show.
#pragma once
#include "cg/image.h"
#include "cg/mesh.h"
#include "interactor.h"

#include <vector>

namespace manip {

// The one object of the scene: a small cube at the origin with three bars along its own
// x (longest), y and z (shortest) axes, so that every orientation looks different.
cg::TriMesh objectMesh();

// The object turned by `orientation` (world coordinates), seen by `camera` in a
// width x height picture (linear RGB).
cg::Image objectPicture(const Quat& orientation, const cg::Camera& camera, int width, int height);

// Over a picture: the ball's outline, and a trail of mouse positions (pixels), one pixel wide.
void drawBall(cg::Image& picture, const Ball& ball);
void drawTrail(cg::Image& picture, const std::vector<Vec2>& trail, const glm::vec3& colour);

// Pictures side by side, 4 white pixels apart (all of the same height).
cg::Image strip(const std::vector<cg::Image>& panels);

// The touch tool's paper: pixels per mm of its pictures, and a window pixel's point on it.
constexpr double kPaperPixelsPerMm = 4;
Vec2 paperPoint(const Vec2& pixel);
// The card's outline (mm) where the similarity puts it: a 40 x 24 mm rectangle with a
// triangular flag on its top side, so a turn and a mirror image show.
std::vector<Vec2> cardOutline(const Similarity2& card);

// What the window shows of an interactor's state: the object (with the ball and the trail of
// the drag under way), the camera's view of it (unicam), or the paper with the card and the
// fingers' trails (touch).
cg::Image livePicture(const Interactor& state);

// A script replayed: the start and the end side by side (touch: the card where it started, as
// an outline, and where it ended, on one sheet).
cg::Image replayPicture(const Script& script);

// The drift picture: the object at the start, then after the closed circleDrag(share, steps)
// turned by the trackball, then by the arcball.
cg::Image driftPicture(double share, int steps);

// Unicam's picture: the view at the start, then after a pan, a dolly and an orbit (the drags
// of unicamDrags()).
std::vector<std::vector<Event>> unicamDrags();
cg::Image unicamPicture();

} // namespace manip
