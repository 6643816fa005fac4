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
    Mat3 m(1.0);
    m[2] = glm::dvec3(t, 1);
    return m;
}

Mat3 rotation(double radians) {
    const double c = std::cos(radians), s = std::sin(radians);
    Mat3 m(1.0);
    m[0] = glm::dvec3(c, s, 0);  // (1, 0) turns to (cos, sin)
    m[1] = glm::dvec3(-s, c, 0); // (0, 1) turns to (-sin, cos)
    return m;
}

Mat3 scaling(Vec2 s) {
    Mat3 m(1.0);
    m[0][0] = s.x;
    m[1][1] = s.y;
    return m;
}

Mat3 shearX(double k) {
    Mat3 m(1.0);
    m[1][0] = k; // (0, 1) goes to (k, 1)
    return m;
}

// Task 10.2 (§10.7): move from.min to the origin, scale the sizes, move the origin to to.min.
Mat3 windowing(const Rect& from, const Rect& to) {
    if (!(finite(from.min) && finite(from.max) && finite(to.min) && finite(to.max)))
        bad("windowing: a rectangle's corner is not finite");
    const Vec2 size = from.max - from.min;
    if (size.x == 0 || size.y == 0) bad("windowing: the source rectangle has no area");
    return translation(to.min) * scaling((to.max - to.min) / size) * translation(-from.min);
}

// Task 10.3 (§10.3.3-10.3.4): a later step multiplies on the left.
Mat3 compose(const std::vector<Mat3>& steps) {
    Mat3 m(1.0);
    for (const Mat3& s : steps) m = s * m;
    return m;
}

Mat3 inverseAffine(const Mat3& m) {
    const Mat2 a = linearPart(m);
    const double det = a[0][0] * a[1][1] - a[1][0] * a[0][1];
    if (!(std::fabs(det) > 1e-14 * glm::length(a[0]) * glm::length(a[1])))
        bad("inverseAffine: the linear part is singular");
    const Mat2 inv = Mat2(Vec2(a[1][1], -a[0][1]), Vec2(-a[1][0], a[0][0])) / det; // adjugate
    Mat3 r(1.0);
    r[0] = glm::dvec3(inv[0], 0);
    r[1] = glm::dvec3(inv[1], 0);
    r[2] = glm::dvec3(-(inv * Vec2(m[2])), 1);
    return r;
}

// Task 10.4 (§10.3.7-10.3.9): the closed form. With a, b / c, d the rows of m, write
// m = [E+F, G-H; G+H, E-F]: a rotation-like part (E, H) plus a reflection-like part (F, G).
// Then m = R(phi) diag(Q+R, Q-R) R(theta) with Q = |(E, H)|, R = |(F, G)|. The second value
// is negative for a reflection (det < 0): flip U's second column and keep s2 = |det| / s1,
// which is accurate even when Q and R nearly cancel.
Svd2 svd(const Mat2& m) {
    const double a = m[0][0], b = m[1][0], c = m[0][1], d = m[1][1];
    const double E = (a + d) / 2, F = (a - d) / 2, G = (c + b) / 2, H = (c - b) / 2;
    const double Q = std::hypot(E, H), R = std::hypot(F, G);
    const double a1 = std::atan2(G, F), a2 = std::atan2(H, E);
    const double theta = (a2 - a1) / 2, phi = (a2 + a1) / 2;
    auto rot = [](double t) { return Mat2(Vec2(std::cos(t), std::sin(t)), Vec2(-std::sin(t), std::cos(t))); };
    Svd2 r;
    r.s1 = Q + R;
    const double det = a * d - b * c;
    r.s2 = r.s1 > 0 ? std::fabs(det) / r.s1 : 0.0;
    r.U = rot(phi);
    if (det < 0) r.U[1] = -r.U[1];
    r.V = glm::transpose(rot(theta));
    return r;
}

Mat2 pseudoinverse(const Mat2& m, double relTol) {
    const Svd2 d = svd(m);
    if (!(d.s1 > 0)) return Mat2(0.0);
    const double i1 = 1 / d.s1, i2 = d.s2 > relTol * d.s1 ? 1 / d.s2 : 0.0;
    Mat2 sigmaPlus(0.0);
    sigmaPlus[0][0] = i1;
    sigmaPlus[1][1] = i2;
    return d.V * sigmaPlus * glm::transpose(d.U);
}

// Task 10.5 (§10.10): the frame's axes and origin are the columns.
Mat3 frameToParent(const Frame& f) {
    Mat3 m(1.0);
    m[0] = glm::dvec3(f.xAxis, 0);
    m[1] = glm::dvec3(f.yAxis, 0);
    m[2] = glm::dvec3(f.origin, 1);
    return m;
}

Mat3 parentToFrame(const Frame& f) {
    const double cross = f.xAxis.x * f.yAxis.y - f.xAxis.y * f.yAxis.x;
    if (!(std::fabs(cross) > 1e-12 * glm::length(f.xAxis) * glm::length(f.yAxis)))
        bad("parentToFrame: the frame's axes are parallel (or zero)");
    return inverseAffine(frameToParent(f));
}

// Task 10.6 (§10.12): tangents go by A, so normals go by (A^-1)^T: n.t stays 0.
Vec2 transformNormal(const Mat3& m, Vec2 n) {
    const Mat2 a = linearPart(m);
    const double det = glm::determinant(a);
    if (!(std::fabs(det) > 1e-14 * glm::length(a[0]) * glm::length(a[1])))
        bad("transformNormal: the map's linear part is singular");
    if (!(glm::length(n) > 0)) bad("transformNormal: the normal is zero");
    return glm::normalize(glm::transpose(glm::inverse(a)) * n);
}

} // namespace xf
