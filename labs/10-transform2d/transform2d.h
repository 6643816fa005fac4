// Lab 10-transform2d: transformations in two dimensions (book chapter 10, §10.1-10.12).
//
// Affine maps of the plane as 3x3 homogeneous matrices: the elementary ones, the windowing
// transform that takes one rectangle to another, composition, the singular value
// decomposition of the linear part and the pseudoinverse it gives, coordinate frames and their
// inverses, and covectors (normals), which transform by the inverse transpose.
//
// Conventions (every test depends on them):
//   - points are columns (x, y, 1), direction vectors (x, y, 0); p' = M p, so in A * B the map
//     B acts first; GLM stores columns: m[c][r] is row r of column c, the translation is m[2];
//   - y is up and angles are in radians, counter-clockwise positive;
//   - everything is double: translations of 1e8 keep eight digits after the point.
//
// This header is given: read it, don't edit it. You write the functions in transform2d.cpp.
#pragma once
#include "cg/canvas.h"
#include "cg/error.h"
#include "cg/todo.h" // CG_TODO, in the starter
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace xf {

using Vec2 = glm::dvec2;
using Mat2 = glm::dmat2;
using Mat3 = glm::dmat3;

inline Vec2 applyToPoint(const Mat3& m, Vec2 p) {
    return Vec2(m * glm::dvec3(p, 1.0));
}
inline Vec2 applyToVector(const Mat3& m, Vec2 v) {
    return Vec2(m * glm::dvec3(v, 0.0));
}
inline Mat2 linearPart(const Mat3& m) {
    return Mat2(Vec2(m[0]), Vec2(m[1]));
}

// Task 10.1 (§10.2-10.3): the elementary transformations.
Mat3 translation(Vec2 t);      // p + t
Mat3 rotation(double radians); // counter-clockwise about the origin
Mat3 scaling(Vec2 s);          // (s.x x, s.y y); negative factors mirror
Mat3 shearX(double k);         // (x + k y, y): horizontal lines slide by k times their height

// An axis-aligned rectangle [min.x, max.x] x [min.y, max.y].
struct Rect {
    Vec2 min, max;
};

// Task 10.2 (§10.7): the windowing transform, the affine map taking rectangle `from` to
// rectangle `to`: from.min to to.min and from.max to to.max (a scale per axis and a
// translation). A `to` with max < min on an axis mirrors that axis. Throws cg::InputError
// when `from` has zero width or height, or a coordinate is not finite.
Mat3 windowing(const Rect& from, const Rect& to);

// Task 10.3 (§10.3.3-10.3.4): composition and inversion. compose(steps) is the one matrix that
// applies steps[0] first, then steps[1], and so on (the identity for no steps).
// inverseAffine(m) inverts an affine map without a general 3x3 inverse: the inverse of the
// linear part A, and the translation -A^-1 t. Throws cg::InputError when A is singular
// (|det A| <= 1e-14 times the product of its columns' lengths, or zero).
Mat3 compose(const std::vector<Mat3>& steps);
Mat3 inverseAffine(const Mat3& m);

// Task 10.4 (§10.3.7-10.3.9): the singular value decomposition m = U diag(s1, s2) V^T of a
// 2x2 matrix, with U and V orthogonal and s1 >= s2 >= 0. Written by hand (the closed form
// for 2x2, or Jacobi rotations); glm has none.
struct Svd2 {
    Mat2 U{1.0}, V{1.0};
    double s1 = 0, s2 = 0; // singular values, s1 >= s2 >= 0
};
Svd2 svd(const Mat2& m);

// The pseudoinverse V diag(1/s1, 1/s2) U^T, where a singular value <= relTol * s1 counts as
// zero (its reciprocal is replaced by 0). Always finite; the zero matrix gives the zero matrix.
Mat2 pseudoinverse(const Mat2& m, double relTol = 1e-10);

// Task 10.5 (§10.10): a coordinate frame: an origin and two axis vectors (independent,
// not necessarily unit or perpendicular), all given in the coordinates of the parent.
struct Frame {
    Vec2 origin{0, 0};
    Vec2 xAxis{1, 0};
    Vec2 yAxis{0, 1};
};
// frameToParent(f) takes coordinates in f to the parent's: (a, b) -> origin + a x + b y.
// parentToFrame(f) is its inverse; it throws cg::InputError when the axes are parallel.
Mat3 frameToParent(const Frame& f);
Mat3 parentToFrame(const Frame& f);

// Task 10.6 (§10.12): a normal (a covector) at a point of a shape, carried by the map
// `m`: by the inverse transpose of m's linear part, then normalized, so that it stays
// perpendicular to the transformed shape. Throws cg::InputError when m's linear part is
// singular or n is zero.
Vec2 transformNormal(const Mat3& m, Vec2 n);

// ---------------------------------------------------------------- given (scene.cpp)

// A small scene graph drawn through frames: a node's frame places it in its parent, its
// shapes are filled polygons in its own coordinates; each node's frame is drawn as two short
// axes (x red, y green).
struct Shape {
    std::vector<Vec2> points;
    glm::vec3 colour{0.0f};
};
struct SceneNode {
    std::string name;
    Frame frame;
    std::vector<Shape> shapes;
    std::vector<SceneNode> children;
};

// The lab's scene: a desk lamp of three links whose joints turn by the given angles (radians).
SceneNode makeLampScene(double baseAngle, double armAngle, double headAngle);

// Draws the tree with the world rectangle `world` windowed onto the whole canvas.
void drawScene(const SceneNode& root, const Rect& world, cg::Canvas& canvas);

// A unit circle under `m` (an ellipse), with its normals carried by transformNormal drawn as
// short segments from `count` points of the curve; `world` windowed onto the canvas.
void drawNormals(const Mat3& m, int count, const Rect& world, cg::Canvas& canvas);

} // namespace xf
