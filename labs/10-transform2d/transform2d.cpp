// Lab 10-transform2d: your file. Book chapter 10, "Transformations in Two Dimensions"
// (§10.1-10.12).
//
// Tasks, in order (handouts/10-transform2d.md has the details and the pictures):
//   10.1 translation, rotation,   the elementary transformations as 3x3 matrices
//        scaling, shearX
//   10.2 windowing                one rectangle onto another
//   10.3 compose, inverseAffine   steps in order as one matrix; the inverse of an affine map
//   10.4 svd, pseudoinverse       the 2x2 SVD by hand, and the pseudoinverse from it
//   10.5 frameToParent,           a coordinate frame's matrix and its inverse
//        parentToFrame
//   10.6 transformNormal          normals (covectors) by the inverse transpose
//
// In GLM, m[c][r] is row r of column c. glm::inverse and glm::transpose are fine to use in
// Task 10.6; write the SVD yourself. Each CG_TODO throws "not implemented" until you replace it.
#include "transform2d.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace xf {

namespace {
[[maybe_unused]] [[noreturn]] void bad(const std::string& what) { throw cg::InputError(what); }
[[maybe_unused]] bool finite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }
} // namespace

// Task 10.1 (§10.2-10.3): each map's columns are where it sends (1, 0), (0, 1) and the origin.
Mat3 translation(Vec2 t) {
    CG_TODO("Task 10.1: the translation by t");
}

Mat3 rotation(double radians) {
    CG_TODO("Task 10.1: the counter-clockwise rotation");
}

Mat3 scaling(Vec2 s) {
    CG_TODO("Task 10.1: the scale by s.x and s.y");
}

Mat3 shearX(double k) {
    CG_TODO("Task 10.1: the shear (x + k y, y)");
}

// Task 10.2 (§10.7): move from.min to the origin, scale the sizes, move the origin to to.min.
Mat3 windowing(const Rect& from, const Rect& to) {
    CG_TODO("Task 10.2: rectangle from onto rectangle to");
}

// Task 10.3 (§10.3.3-10.3.4): a later step multiplies on the left.
Mat3 compose(const std::vector<Mat3>& steps) {
    CG_TODO("Task 10.3: steps[0] first, then steps[1], ...");
}

Mat3 inverseAffine(const Mat3& m) {
    CG_TODO("Task 10.3: invert the linear part, then the translation");
}

// Task 10.4 (§10.3.7-10.3.9): the closed form. With a, b / c, d the rows of m, write
// m = [E+F, G-H; G+H, E-F]: a rotation-like part (E, H) plus a reflection-like part (F, G).
// Then m = R(phi) diag(Q+R, Q-R) R(theta) with Q = |(E, H)|, R = |(F, G)|. The second value
// is negative for a reflection (det < 0): flip U's second column and keep s2 = |det| / s1,
// which is accurate even when Q and R nearly cancel.
Svd2 svd(const Mat2& m) {
    CG_TODO("Task 10.4: m = U diag(s1, s2) V^T, s1 >= s2 >= 0");
}

Mat2 pseudoinverse(const Mat2& m, double relTol) {
    CG_TODO("Task 10.4: V diag(1/s) U^T, tiny s counted as 0");
}

// Task 10.5 (§10.10): the frame's axes and origin are the columns.
Mat3 frameToParent(const Frame& f) {
    CG_TODO("Task 10.5: the frame's matrix");
}

Mat3 parentToFrame(const Frame& f) {
    CG_TODO("Task 10.5: the frame's inverse");
}

// Task 10.6 (§10.12): tangents go by A, so normals go by (A^-1)^T: n.t stays 0.
Vec2 transformNormal(const Mat3& m, Vec2 n) {
    CG_TODO("Task 10.6: the normal by the inverse transpose");
}

} // namespace xf
