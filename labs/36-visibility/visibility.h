// Lab 36-visibility (given): the types and the functions of your file, visibility.cpp. Book
// chapter 36, "Visibility Determination": depth-buffer encodings (§36.3, §36.3.1), a
// rasterizer that takes several coverage samples per pixel (§36.9.1), culling and clipping to
// the frustum (§36.5, §36.6), and the list-priority orders: the painter's (§36.4.1) and a BSP
// tree's (§36.4.3).
//
// Conventions: world and eye space as OpenGL's (cg/camera.h): the eye looks down -z, and a
// point's distance in front of the eye is -z_eye. Clip space is the cube -w <= x, y, z <= w.
// Screen space is pixels: x to the right, y down from the top row, pixel (x, y) the square
// [x, x + 1] x [y, y + 1]. Window depth d runs from 0 at the near plane to 1 at the far plane.
#pragma once
#include "cg/todo.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace visibility {

// ---------------------------------------------------------------- Task 36.1: depth encodings

// How a depth buffer stores window depth d (§36.3.1).
enum class Encoding {
    Fixed16,       // round(d * (2^16 - 1)), d clamped to [0, 1] first
    Fixed24,       // round(d * (2^24 - 1)), the same
    Float32,       // d rounded to the nearest float
    ReversedFloat, // 1 - d rounded to the nearest float: 1 at the near plane, 0 at the far one
};

struct EncodingInfo {
    Encoding encoding;
    const char* name; // for --encoding and file names
    const char* what; // for pictures and tables
};
inline constexpr std::array<EncodingInfo, 4> kEncodings = {{
    {Encoding::Fixed16, "fixed16", "16-bit fixed"},
    {Encoding::Fixed24, "fixed24", "24-bit fixed"},
    {Encoding::Float32, "float", "32-bit float"},
    {Encoding::ReversedFloat, "reversed", "reversed float"},
}};

// What a buffer holds before anything is drawn: the far plane's code (given).
inline double clearDepth(Encoding e) {
    switch (e) {
    case Encoding::Fixed16:
        return 65535.0;
    case Encoding::Fixed24:
        return 16777215.0;
    case Encoding::Float32:
        return 1.0;
    case Encoding::ReversedFloat:
        return 0.0;
    }
    return 1.0;
}

// Window depth of a point `distance` in front of the eye under OpenGL's perspective matrix with
// near and far planes zNear < zFar: 0 at zNear, 1 at zFar, hyperbolic between (§36.3).
double windowDepth(double distance, double zNear, double zFar);

// The code a buffer of encoding e stores for window depth d: an integer for the fixed
// encodings (held exactly in the double), a float's value for the float ones.
double encodeDepth(Encoding e, double d);

// Whether stored code a is strictly nearer the eye than stored code b.
bool nearer(Encoding e, double a, double b);

// ---------------------------------------------------------------- Tasks 36.2-36.3: the rasterizer

// A triangle of the scene, in world space, counter-clockwise seen from its front.
struct Triangle {
    glm::dvec3 a, b, c;
    glm::vec3 colour{0.8f}; // linear RGB
    int id = 0;             // which triangle of the scene (pieces of a split one keep it)
};
using Triangles = std::vector<Triangle>;

// A triangle after projection: x, y in pixels, z its window depth d (affine across the screen,
// so it may be interpolated linearly there).
struct ScreenTriangle {
    std::array<glm::dvec3, 3> p;
    glm::vec3 colour{0.8f};
    int id = 0;
};

// Each pixel holds n x n samples, at (x + (i + 1/2) / n, y + (j + 1/2) / n) for i, j < n.
// Sample (i, j) of pixel (x, y) is entry ((y * width + x) * n + j) * n + i of each array.
struct SampleBuffer {
    int width = 0, height = 0;
    int n = 1; // samples per pixel side: n * n per pixel
    Encoding encoding = Encoding::Float32;
    std::vector<double> depth;     // stored codes; clearDepth(encoding) where nothing is drawn
    std::vector<glm::vec3> colour; // the background where nothing is drawn
    std::vector<int> id;           // -1 where nothing is drawn
};

// A buffer with every sample cleared (given).
SampleBuffer clearedBuffer(int width, int height, int n, Encoding e, glm::vec3 background);

// Task 36.2: draws the triangles into the buffer in order, a sample covered when it is inside
// the triangle or on a top or left edge (either winding), its depth interpolated and encoded,
// kept only when nearer than what the sample holds (depthTest) or always (the list-priority
// orders, depthTest false).
void rasterize(const std::vector<ScreenTriangle>& triangles, SampleBuffer& buffer,
               bool depthTest = true);

// Task 36.3: the picture: each pixel the mean colour of its n x n samples (§36.9.1).
std::vector<glm::vec3> resolve(const SampleBuffer& buffer);

// ---------------------------------------------------------------- Task 36.4: culling

// Whether a triangle in clip space lies wholly outside one plane of the frustum (§36.5.1):
// all three corners beyond x = w, or all beyond x = -w, ..., z = w, z = -w.
bool outsideFrustum(const std::array<glm::dvec4, 3>& clip);

// Whether a triangle faces away from an eye at `eye` (§36.6): the eye is on the back side of
// its plane or in it. World space, counter-clockwise from the front.
bool facesAway(const Triangle& t, glm::dvec3 eye);

// ---------------------------------------------------------------- Task 36.5: clipping

// The polygon left of a triangle in clip space inside all six planes of the frustum (§36.5.2,
// §36.5.3), in order; empty when nothing is left. At most 9 corners.
std::vector<glm::dvec4> clipToFrustum(const std::array<glm::dvec4, 3>& clip);

// ---------------------------------------------------------------- Task 36.6: the painter's order

// The triangles sorted for the painter's algorithm (§36.4.1): farthest first, by the farthest
// corner's distance from the eye along the view direction `forward` (unit); ties keep their
// order.
Triangles painterOrder(const Triangles& scene, glm::dvec3 eye, glm::dvec3 forward);

// ---------------------------------------------------------------- Task 36.7: BSP order

// A plane n . x = offset (n unit); in front is n . x > offset.
struct Plane {
    glm::dvec3 n{0.0, 0.0, 1.0};
    double offset = 0;
};

// A corner within this distance of a plane is on it (world units; the scenes are about 1 to
// 10 units across).
inline constexpr double kOnPlane = 1e-9;

// Splits t by the plane into the pieces in front and behind (§36.4.3): a triangle wholly on
// one side (corners on the plane allowed) goes whole to that side, one in the plane goes to
// `front`; a straddling one becomes three pieces (two on one side), or two when the plane
// passes through a corner. Pieces keep t's colour, id and winding.
void splitTriangle(const Triangle& t, const Plane& plane, Triangles& front, Triangles& back);

// A BSP tree (§36.4.3): node k's plane is that of its first triangle; `here` are the triangles
// in that plane; children index `nodes`, -1 for none.
struct BspNode {
    Plane plane;
    Triangles here;
    int front = -1, back = -1;
};
struct BspTree {
    std::vector<BspNode> nodes;
    int root = -1;
};

// The tree of a scene: the first triangle's plane at the root, the rest split by it and the
// two sides built the same way. Degenerate (zero-area) triangles are left out.
BspTree buildBsp(const Triangles& scene);

// Every triangle of the tree, far to near as seen from `eye`: at each node the side the eye is
// not on, the node's own, then the eye's side.
Triangles bspBackToFront(const BspTree& tree, glm::dvec3 eye);

} // namespace visibility
