// Tests of lab 10-transform2d. Suites: Unit (each task against values worked out by hand or
// checked through identities such as U S V^T = M) and Images (the lamp drawn through frames,
// an ellipse with its normals). Extremes are in extremes_test.cpp. Test names carry the task
// id (Task4_ = Task 10.4).
#include "support.h"

using namespace xf;
using namespace xftest;

// ---------------------------------------------------------------- Task 10.1: elementary maps

TEST(Unit, Task1_TranslationMovesPointsNotVectors) {
    const Mat3 m = translation({3, -2});
    EXPECT_NEAR(glm::distance(applyToPoint(m, {1, 1}), Vec2(4, -1)), 0.0, 1e-15);
    EXPECT_NEAR(glm::distance(applyToVector(m, {1, 1}), Vec2(1, 1)), 0.0, 1e-15)
        << "a direction (w = 0) is not moved by a translation (§10.5): t goes in the third "
           "column, m[2]";
}

// A quarter turn counter-clockwise takes x to y and y to -x.
TEST(Unit, Task1_RotationTurnsCounterClockwise) {
    const Mat3 m = rotation(M_PI / 2);
    const Vec2 x = applyToPoint(m, {1, 0});
    EXPECT_NEAR(glm::distance(x, Vec2(0, 1)), 0.0, 1e-15)
        << "rotation by +90 degrees took (1, 0) to (" << x.x << ", " << x.y
        << "), expected "
           "(0, 1): positive angles turn counter-clockwise; (0, -1) means the matrix is "
           "transposed (GLM's m[c][r] is column c) (§10.2)";
    EXPECT_NEAR(glm::distance(applyToPoint(m, {0, 1}), Vec2(-1, 0)), 0.0, 1e-15);
    const Mat3 r = rotation(M_PI / 6); // 30 degrees: (cos 30, sin 30)
    EXPECT_NEAR(glm::distance(applyToPoint(r, {2, 0}), Vec2(std::sqrt(3.0), 1)), 0.0, 1e-15);
}

TEST(Unit, Task1_ScalingAndShear) {
    EXPECT_NEAR(glm::distance(applyToPoint(scaling({2, -3}), {1, 1}), Vec2(2, -3)), 0.0, 1e-15);
    const Mat3 h = shearX(0.5);
    EXPECT_NEAR(glm::distance(applyToPoint(h, {0, 2}), Vec2(1, 2)), 0.0, 1e-15)
        << "the shear (x + k y, y) slides a point at height 2 by 2k (§10.2)";
    EXPECT_NEAR(glm::distance(applyToPoint(h, {3, 0}), Vec2(3, 0)), 0.0, 1e-15)
        << "the x axis stays put under a horizontal shear";
}

// ---------------------------------------------------------------- Task 10.2: windowing

// [1, 3] x [2, 6] onto [10, 14] x [0, 2]: corners to corners, the centre to the centre.
TEST(Unit, Task2_WindowingMapsCorners) {
    const Mat3 m = windowing({{1, 2}, {3, 6}}, {{10, 0}, {14, 2}});
    const Vec2 lo = applyToPoint(m, {1, 2});
    EXPECT_NEAR(glm::distance(lo, Vec2(10, 0)), 0.0, 1e-14)
        << "from.min went to (" << lo.x << ", " << lo.y
        << "), expected to.min (10, 0): the "
           "windowing transform needs a translation (to the origin, scale, back out), not "
           "only the scale (§10.7)";
    EXPECT_NEAR(glm::distance(applyToPoint(m, {3, 6}), Vec2(14, 2)), 0.0, 1e-14);
    EXPECT_NEAR(glm::distance(applyToPoint(m, {2, 4}), Vec2(12, 1)), 0.0, 1e-14);
}

// A target whose y runs the other way (max below min) mirrors y, as a screen does.
TEST(Unit, Task2_WindowingCanMirror) {
    const Mat3 m = windowing({{-1, -1}, {1, 1}}, {{0, 100}, {200, 0}});
    EXPECT_NEAR(glm::distance(applyToPoint(m, {-1, 1}), Vec2(0, 0)), 0.0, 1e-12)
        << "the top left (-1, 1) goes to (0, 0) when to.min.y = 100 > to.max.y = 0";
    EXPECT_NEAR(glm::distance(applyToPoint(m, {0.5, -0.5}), Vec2(150, 75)), 0.0, 1e-12);
}

// ---------------------------------------------------------------- Task 10.3: composition

// First translate by (1, 0), then turn a quarter: (1, 0) -> (2, 0) -> (0, 2).
TEST(Unit, Task3_ComposeAppliesTheFirstStepFirst) {
    const Mat3 m = compose({translation({1, 0}), rotation(M_PI / 2)});
    const Vec2 p = applyToPoint(m, {1, 0});
    EXPECT_NEAR(glm::distance(p, Vec2(0, 2)), 0.0, 1e-14)
        << "compose({T, R}) took (1, 0) to (" << p.x << ", " << p.y
        << "), expected (0, 2): "
           "steps[0] acts first, so it stands rightmost, M = R T; (1, 1) means the product is "
           "reversed (§10.3.3)";
    EXPECT_LE(maxDifference(compose({}), Mat3(1.0)), 0.0) << "no steps: the identity";
}

TEST(Unit, Task3_InverseUndoes) {
    const Mat3 m = affineRows(2, 1, 5, -1, 3, -4); // det 7
    EXPECT_LE(maxDifference(inverseAffine(m) * m, Mat3(1.0)), 1e-14);
    EXPECT_LE(maxDifference(m * inverseAffine(m), Mat3(1.0)), 1e-14);
    // By hand: A^-1 = [3 -1; 1 2] / 7, and -A^-1 t = -(15 + 4, 5 - 8) / 7 = (-19/7, 3/7).
    const Mat3 inv = inverseAffine(m);
    EXPECT_NEAR(inv[2][0], -19.0 / 7, 1e-14);
    EXPECT_NEAR(inv[2][1], 3.0 / 7, 1e-14);
    expectRefused([] { inverseAffine(affineRows(1, 2, 0, 2, 4, 0)); }, "a singular map");
}

// ---------------------------------------------------------------- Task 10.4: SVD

namespace {
// Checks U S V^T = m, U and V orthogonal, and the values sorted and non-negative.
void expectGoodSvd(const Mat2& m, const std::string& what) {
    const Svd2 d = svd(m);
    Mat2 s(0.0);
    s[0][0] = d.s1;
    s[1][1] = d.s2;
    const double scale = std::max(1.0, d.s1);
    EXPECT_LE(maxDifference(d.U * s * glm::transpose(d.V), m), 1e-13 * scale)
        << what << ": U diag(s1, s2) V^T should give the matrix back";
    EXPECT_LE(maxDifference(glm::transpose(d.U) * d.U, Mat2(1.0)), 1e-13) << what << ": U^T U = I";
    EXPECT_LE(maxDifference(glm::transpose(d.V) * d.V, Mat2(1.0)), 1e-13) << what << ": V^T V = I";
    EXPECT_GE(d.s2, 0.0) << what
                         << ": singular values are non-negative; a reflection's sign "
                            "goes into U or V (§10.3.7-10.3.8)";
    EXPECT_GE(d.s1, d.s2) << what << ": singular values are sorted, s1 >= s2";
}
} // namespace

// diag(3, -2) is a reflection: its singular values are 3 and 2, not 3 and -2.
TEST(Unit, Task4_SingularValuesSortedAndNonNegative) {
    const Svd2 d = svd(rows(3, 0, 0, -2));
    EXPECT_NEAR(d.s1, 3, 1e-14);
    EXPECT_NEAR(d.s2, 2, 1e-14) << "singular values are non-negative and sorted: the sign of "
                                   "a reflection goes into U or V (§10.3.7-10.3.8)";
    const Svd2 e = svd(rows(1, 0, 0, 5));
    EXPECT_NEAR(e.s1, 5, 1e-14) << "sorted: the larger first";
    EXPECT_NEAR(e.s2, 1, 1e-14);
    expectGoodSvd(rows(3, 0, 0, -2), "diag(3, -2)");
    expectGoodSvd(rows(1, 0, 0, 5), "diag(1, 5)");
}

// [2 1; 1 2] has eigenvalues 3 and 1 and is symmetric positive: singular values 3 and 1.
// [1 1; 0 1] (a shear) has s1 s2 = 1 and s1^2 + s2^2 = 3: s = (sqrt5 +- 1) / 2.
TEST(Unit, Task4_KnownSingularValues) {
    const Svd2 a = svd(rows(2, 1, 1, 2));
    EXPECT_NEAR(a.s1, 3, 1e-14);
    EXPECT_NEAR(a.s2, 1, 1e-14);
    const Svd2 b = svd(rows(1, 1, 0, 1));
    EXPECT_NEAR(b.s1, (std::sqrt(5.0) + 1) / 2, 1e-14) << "the golden ratio";
    EXPECT_NEAR(b.s2, (std::sqrt(5.0) - 1) / 2, 1e-14);
}

TEST(Unit, Task4_DecomposesManyMatrices) {
    const double entries[][4] = {{1, 2, 3, 4},   {0, -1, 1, 0},    {5, 0, 0, 5},
                                 {-2, 3, 1, -4}, {0, 0, 0, 1},     {1e3, 1, -1, 1e-3},
                                 {-1, 0, 0, -1}, {0.3, -7, 2, 0.1}};
    for (const auto& e : entries)
        expectGoodSvd(rows(e[0], e[1], e[2], e[3]),
                      "[" + std::to_string(e[0]) + " " + std::to_string(e[1]) + "; " +
                          std::to_string(e[2]) + " " + std::to_string(e[3]) + "]");
}

// An invertible matrix's pseudoinverse is its inverse; a rank-1 one satisfies A A+ A = A.
TEST(Unit, Task4_Pseudoinverse) {
    const Mat2 a = rows(2, 1, -1, 3);
    EXPECT_LE(maxDifference(pseudoinverse(a), glm::inverse(a)), 1e-14);
    const Mat2 r = rows(1, 2, 2, 4); // rank 1: (1, 2)(1, 2)^T; its pseudoinverse is r / 25
    EXPECT_LE(maxDifference(pseudoinverse(r), r / 25.0), 1e-14)
        << "for u u^T with |u|^2 = 5, the pseudoinverse is u u^T / 25";
    EXPECT_LE(maxDifference(r * pseudoinverse(r) * r, r), 1e-13) << "A A+ A = A";
}

// ---------------------------------------------------------------- Task 10.5: frames

// A frame at (2, 1) whose x axis is (0, 2) and y axis (-1, 0): (1, 1) in it is (2, 1) + (0, 2)
// + (-1, 0) = (1, 3) in the parent.
TEST(Unit, Task5_FrameToParent) {
    const Frame f{{2, 1}, {0, 2}, {-1, 0}};
    EXPECT_NEAR(glm::distance(applyToPoint(frameToParent(f), {1, 1}), Vec2(1, 3)), 0.0, 1e-15)
        << "(a, b) in the frame is origin + a xAxis + b yAxis in the parent: the axes are the "
           "first two columns, the origin the third (§10.10)";
    EXPECT_NEAR(glm::distance(applyToPoint(frameToParent(f), {0, 0}), Vec2(2, 1)), 0.0, 1e-15);
}

TEST(Unit, Task5_ParentToFrameInverts) {
    const Frame f{{-3, 4}, {1, 1}, {-0.5, 2}};
    EXPECT_LE(maxDifference(parentToFrame(f) * frameToParent(f), Mat3(1.0)), 1e-14);
    // The frame's own origin is (0, 0) in it; origin + xAxis is (1, 0).
    EXPECT_NEAR(glm::distance(applyToPoint(parentToFrame(f), {-2, 5}), Vec2(1, 0)), 0.0, 1e-14);
    expectRefused([] { parentToFrame({{0, 0}, {1, 2}, {2, 4}}); }, "parallel axes");
}

// ---------------------------------------------------------------- Task 10.6: normals

// The unit circle under scale (2, 1): at angle 45 degrees the tangent (-1, 1) becomes (-2, 1);
// the normal must stay perpendicular to it: (1/2, 1) normalized, not (2, 1).
TEST(Unit, Task6_NormalStaysPerpendicularUnderNonuniformScale) {
    const Mat3 m = scaling({2, 1});
    const Vec2 n = transformNormal(m, Vec2(1, 1) / std::sqrt(2.0));
    const Vec2 tangent = applyToVector(m, {-1, 1});
    EXPECT_NEAR(glm::dot(n, tangent), 0.0, 1e-14)
        << "the normal (" << n.x << ", " << n.y
        << ") is not perpendicular to the transformed "
           "tangent: normals transform by the inverse transpose of the linear part, not by the "
           "matrix (§10.12)";
    EXPECT_NEAR(glm::distance(n, Vec2(1, 2) / std::sqrt(5.0)), 0.0, 1e-14);
}

TEST(Unit, Task6_NormalsAreUnitAndIgnoreTranslation) {
    const Mat3 m = translation({100, -7}) * rotation(0.7) * scaling({3, 0.5}) * shearX(0.4);
    for (double a = 0; a < 6.28; a += 0.5) {
        const Vec2 n0(std::cos(a), std::sin(a)), t0(-std::sin(a), std::cos(a));
        const Vec2 n = transformNormal(m, n0);
        EXPECT_NEAR(glm::length(n), 1.0, 1e-14) << "normalized";
        EXPECT_NEAR(glm::dot(n, glm::normalize(applyToVector(m, t0))), 0.0, 1e-14) << a;
        const Vec2 moved = transformNormal(translation({-5e3, 2}) * m, n0);
        EXPECT_NEAR(glm::distance(n, moved), 0.0, 1e-14) << "a translation leaves normals alone";
    }
    expectRefused([] { transformNormal(scaling({1, 0}), {0, 1}); }, "a singular map");
}

// ---------------------------------------------------------------- Images

TEST(Images, Task5_LampThroughFrames) {
    cg::testing::expectMatchesReference(
        "lamp", lampPicture(25 * M_PI / 180, -70 * M_PI / 180, 40 * M_PI / 180),
        "the lamp's links come apart or sit in the wrong place: a frame's matrix has its axes "
        "as columns and its origin as the translation (Task 10.5); the whole picture shifted "
        "or squashed: the windowing transform (Task 10.2); links turning the wrong way: "
        "rotation (Task 10.1)");
}

TEST(Images, Task6_EllipseNormals) {
    cg::testing::expectMatchesReference(
        "normals", normalsPicture(translation({0.3, 0}) * rotation(0.5) * scaling({2.5, 1})),
        "the red normals should stand perpendicular to the ellipse; leaning normals were "
        "carried by the matrix instead of its inverse transpose (§10.12)");
}
