// Lab 10-transform2d at the edges of its domain (handouts/README.md: near-singular matrices, huge
// translations; and rotations by 2 pi k for large k). Each test names the failure it guards
// against.
#include "support.h"

using namespace xf;
using namespace xftest;

// Guards against NaN or 1e12-sized entries from inverting a singular value that is only
// rounding: s2 / s1 = 1e-12 must count as zero, and the pseudoinverse stays near 1/s1.
TEST(Extremes, Task4_NearSingularPseudoinverseStaysFinite) {
    const Mat2 r = linearPart(rotation(0.4)), q = linearPart(rotation(-1.1));
    Mat2 d(0.0);
    d[0][0] = 2;
    d[1][1] = 2e-12;
    const Mat2 m = r * d * q;
    const Svd2 s = svd(m);
    EXPECT_NEAR(s.s1, 2, 1e-13);
    EXPECT_GE(s.s2, 0.0);
    EXPECT_LT(s.s2, 1e-11) << "the smallest singular value is 2e-12 (up to rounding)";
    const Mat2 p = pseudoinverse(m);
    EXPECT_TRUE(finite(p)) << "no NaN or infinity";
    // Dropping s2, the pseudoinverse is q^T diag(1/2, 0) r^T, of norm 1/2.
    Mat2 dp(0.0);
    dp[0][0] = 0.5;
    EXPECT_LE(maxDifference(p, glm::transpose(q) * dp * glm::transpose(r)), 1e-10)
        << "a singular value below relTol * s1 counts as zero: its reciprocal is 0, not 5e11";
}

// Guards against 0/0 in the SVD of exactly singular matrices (the zero matrix, rank 1).
TEST(Extremes, Task4_ExactlySingularMatrices) {
    const Svd2 z = svd(Mat2(0.0));
    EXPECT_EQ(z.s1, 0.0);
    EXPECT_EQ(z.s2, 0.0);
    EXPECT_TRUE(finite(z.U) && finite(z.V)) << "the zero matrix: any orthogonal U, V, no NaN";
    EXPECT_LE(maxDifference(pseudoinverse(Mat2(0.0)), Mat2(0.0)), 0.0) << "pinv(0) = 0";
    const Mat2 r = rows(0, 3, 0, 4); // rank 1: s1 = 5, s2 = 0
    const Svd2 s = svd(r);
    EXPECT_NEAR(s.s1, 5, 1e-14);
    EXPECT_NEAR(s.s2, 0, 1e-14);
    EXPECT_TRUE(finite(pseudoinverse(r)));
    EXPECT_LE(maxDifference(r * pseudoinverse(r) * r, r), 1e-13);
}

// Guards against losing the digits of a huge translation: T(1e8, -1e8) R(0.3), inverted and
// composed back, leaves the identity to within double's spacing at 1e8 (1.5e-8); in float the
// error is about 8 units (the handout shows it).
TEST(Extremes, Task3_HugeTranslationsKeepPrecision) {
    const Mat3 m = compose({rotation(0.3), translation({1e8, -1e8})});
    const Mat3 back = inverseAffine(m) * m;
    EXPECT_LE(maxDifference(back, Mat3(1.0)), 1e-7);
    const Vec2 p(1e8 + 0.5, 0.25);
    EXPECT_LE(glm::distance(applyToPoint(inverseAffine(m), applyToPoint(m, p)), p), 1e-7)
        << "the round trip of a point near 1e8: invert the linear part and the translation "
           "separately, in double";
}

// Guards against an angle that drifts over many whole turns: 2 pi k for k up to 1e6 is the
// identity to about k * 1e-15.
TEST(Extremes, Task1_RotationByManyWholeTurns) {
    for (double k : {1.0, 1e3, 1e6})
        EXPECT_LE(maxDifference(rotation(2 * M_PI * k), Mat3(1.0)), 1e-15 * k + 1e-15) << k;
}

// Guards against error that grows with each product: 1000 steps of 2 pi / 1000 compose to the
// identity. (Task 10.3's, since it composes; Task 10.1's rotations are its input.)
TEST(Extremes, Task3_ThousandSmallTurnsComposeToOne) {
    std::vector<Mat3> steps(1000, rotation(2 * M_PI / 1000));
    EXPECT_LE(maxDifference(compose(steps), Mat3(1.0)), 1e-12);
}

// Guards against a windowing transform that divides by zero on a degenerate rectangle.
TEST(Extremes, Task2_DegenerateWindowRefused) {
    expectRefused([] { windowing({{1, 1}, {1, 5}}, {{0, 0}, {1, 1}}); }, "zero width");
    expectRefused([] { windowing({{0, 0}, {1, 1}}, {{0, 0}, {NAN, 1}}); }, "a NaN corner");
}

// Guards against a normal that flips or vanishes under a nearly flat (but invertible) map.
TEST(Extremes, Task6_NormalsUnderExtremeScale) {
    const Mat3 m = scaling({1e6, 1e-6});
    const Vec2 n = transformNormal(m, Vec2(1, 1) / std::sqrt(2.0));
    EXPECT_NEAR(glm::length(n), 1.0, 1e-12);
    EXPECT_NEAR(glm::distance(n, Vec2(1e-12, 1)), 0.0, 1e-12)
        << "squashed flat in y, the circle's normals all point (almost) along y";
}
