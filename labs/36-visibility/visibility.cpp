// Lab 36-visibility: your file. Book chapter 36, "Visibility Determination" (§36.3-36.6,
// §36.4.3, §36.9.1).
//
// Tasks, in order (handouts/36-visibility.md has the details and the pictures):
//   36.1 windowDepth, encodeDepth, nearer   depth-buffer encodings: fixed, float, reversed
//   36.2 rasterize                          coverage and the depth test, n x n samples a pixel
//   36.3 resolve                            supersampled antialiasing: the mean of the samples
//   36.4 outsideFrustum, facesAway          frustum and backface culling
//   36.5 clipToFrustum                      clipping to all six planes, in clip space
//   36.6 painterOrder                       the painter's algorithm's order
//   36.7 splitTriangle, buildBsp, bspBackToFront   a BSP tree and its far-to-near order
//
// Each CG_TODO throws "not implemented" until you replace it with your code.
#include "visibility.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace visibility {

// Task 36.1 (§36.3): d = f (distance - n) / ((f - n) distance): OpenGL's z_ndc mapped from
// [-1, 1] to [0, 1].
double windowDepth(double distance, double zNear, double zFar) {
    CG_TODO("Task 36.1: OpenGL's depth, 0 at the near plane and 1 at the far one");
}

// Task 36.1 (§36.3.1): fixed point clamps d to [0, 1], then rounds d (2^bits - 1); float rounds
// d; reversed float rounds 1 - d.
double encodeDepth(Encoding e, double d) {
    CG_TODO("Task 36.1: the code each encoding stores for d");
}

// Task 36.1 (§36.3.1): smaller is nearer, except for reversed depth, where larger is.
bool nearer(Encoding e, double a, double b) {
    CG_TODO("Task 36.1: which code is nearer, for each encoding");
}

// Task 36.2 (§36.9.1, and lab 15's §15.6 loop): for each triangle, the samples in its bounding
// box: the three edge functions (top-left rule on ties), d by the barycentric weights, encoded,
// and the depth test.
void rasterize(const std::vector<ScreenTriangle>& triangles, SampleBuffer& buffer, bool depthTest) {
    CG_TODO("Task 36.2: the samples each triangle covers, and the depth test");
}

// Task 36.3 (§36.9.1): each pixel's n * n samples are consecutive; their mean.
std::vector<glm::vec3> resolve(const SampleBuffer& buffer) {
    CG_TODO("Task 36.3: the mean of each pixel's samples");
}

// Task 36.4 (§36.5.1): for each of the six planes, all three corners strictly beyond it.
bool outsideFrustum(const std::array<glm::dvec4, 3>& clip) {
    CG_TODO("Task 36.4: all three corners beyond one plane of the frustum");
}

// Task 36.4 (§36.6): the normal (b - a) x (c - a) points out of the front; the eye sees the
// front only when (eye - a) . n > 0.
bool facesAway(const Triangle& t, glm::dvec3 eye) {
    CG_TODO("Task 36.4: the eye behind the triangle's plane, or in it");
}

// Task 36.5 (§36.5.2, §36.5.3): Sutherland-Hodgman against each plane in turn; a corner q is
// inside the plane side * q[axis] <= w when w - side * q[axis] >= 0, and an edge crossing it
// is cut where that quantity is 0 (it is linear along the edge in clip space).
std::vector<glm::dvec4> clipToFrustum(const std::array<glm::dvec4, 3>& clip) {
    CG_TODO("Task 36.5: Sutherland-Hodgman against the six planes in clip space");
}

// Task 36.6 (§36.4.1): key = the largest (corner - eye) . forward; a stable sort, largest first.
Triangles painterOrder(const Triangles& scene, glm::dvec3 eye, glm::dvec3 forward) {
    CG_TODO("Task 36.6: farthest corner first");
}

// Task 36.7 (§36.4.3): signed distances of the corners (within kOnPlane is 0); all >= 0 front,
// all <= 0 back; otherwise walk the edges, keeping corners on their side and cutting each edge
// whose ends have opposite signs, and fan each side's polygon.
void splitTriangle(const Triangle& t, const Plane& plane, Triangles& front, Triangles& back) {
    CG_TODO("Task 36.7: the pieces in front of the plane and behind it");
}

// Task 36.7 (§36.4.3): drop degenerate triangles, then build recursively.
BspTree buildBsp(const Triangles& scene) {
    CG_TODO("Task 36.7: the tree, the first triangle's plane at each node");
}

// Task 36.7 (§36.4.3): in order: the far side, the node's own triangles, the near side.
Triangles bspBackToFront(const BspTree& tree, glm::dvec3 eye) {
    CG_TODO("Task 36.7: far side, the node, near side");
}

} // namespace visibility
