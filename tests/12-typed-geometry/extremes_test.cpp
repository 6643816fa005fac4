// Lab 12-typed-geometry at the edges of its domain (handouts/README.md: projective transforms at w near 0;
// here also large coordinates and nearly singular transforms), and calls that must be refused.
// Each Extremes test names the failure it guards against.
#include "typed_geometry.h"
#include "typed_test_support.h"
#include <cmath>
#include <gtest/gtest.h>
#include <limits>

using namespace typed;
using typed::testing::expectThrows;
using typed::testing::maxDifference;

namespace {
const float kNaN = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();

bool finite(glm::vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// The pinhole (x, y, z, 1) -> (x, y, z, z), as in the Unit tests.
ProjectiveTransform3 pinhole() {
    glm::mat4 m(1.0f);
    m[2][3] = 1;
    m[3][3] = 0;
    return ProjectiveTransform3(m);
}
} // namespace

// ---------------------------------------------------------------- w near 0 (Task 12.6)
//
// The policy (typed_geometry.h): homogeneousDivide returns a point only when every quotient is
// a finite float; w = 0 (either sign) and non-finite quotients give std::nullopt, so no inf or
// NaN ever leaves it unannounced. Negative w divides: it is the same point as -h.

// Guards against: x/0 = inf and 0/0 = NaN leaving the divide as if they were coordinates.
TEST(Extremes, Task6_WExactlyZeroIsAPointAtInfinity) {
    const char* why = "w = 0 is a point at infinity (a direction), with no finite coordinates: "
                      "return std::nullopt, not inf or NaN (§12.5)";
    EXPECT_EQ(homogeneousDivide(HomogeneousPoint3(1, 2, 3, 0)), std::nullopt) << why;
    EXPECT_EQ(homogeneousDivide(HomogeneousPoint3(1, 2, 3, -0.0f)), std::nullopt) << why;
    EXPECT_EQ(homogeneousDivide(HomogeneousPoint3(0, 0, 0, 0)), std::nullopt) << why;
}

// Guards against: refusing points merely because w is small. (3e-30, 6e-30, -3e-30, 1e-30) is
// the point (3, 6, -3), and (1e-5, 0, 0, 1e-30) the point (1e25, 0, 0): far, but finite.
TEST(Extremes, Task6_TinyWStillDividesWhenTheQuotientIsFinite) {
    const std::optional<Point3> a =
        homogeneousDivide(HomogeneousPoint3(3e-30f, 6e-30f, -3e-30f, 1e-30f));
    ASSERT_TRUE(a.has_value()) << "w = 1e-30 is small, not zero: the point is (3, 6, -3)";
    EXPECT_LE(maxDifference(a->coords(), glm::vec3(3, 6, -3)), 1e-5f);
    const std::optional<Point3> b = homogeneousDivide(HomogeneousPoint3(1e-5f, 0, 0, 1e-30f));
    ASSERT_TRUE(b.has_value()) << "1e-5 / 1e-30 = 1e25 is a finite float";
    EXPECT_NEAR(b->x() / 1e25f, 1.0f, 1e-5f);
}

// Guards against: multiplying by 1/w. With w = 2^-130, a subnormal float, 1/w = 2^130 overflows
// to inf, yet 3 * 2^-130 / 2^-130 = 3 exactly: h = 2^-130 (3, 2, 1, 1) is the point (3, 2, 1).
TEST(Extremes, Task6_SubnormalWDividesWithoutAReciprocal) {
    const float w = std::ldexp(1.0f, -130);
    EXPECT_EQ(homogeneousDivide(HomogeneousPoint3(3 * w, 2 * w, w, w)), Point3(3, 2, 1))
        << "divide each coordinate by w; 1/w overflows where x/w does not (§12.5)";
}

// Guards against: inf escaping when w is tiny but not 0: 1e10 / 1e-30 = 1e40 > FLT_MAX.
TEST(Extremes, Task6_QuotientBeyondFloatIsAtInfinity) {
    EXPECT_EQ(homogeneousDivide(HomogeneousPoint3(1e10f, 0, 0, 1e-30f)), std::nullopt)
        << "x/w overflowed to inf: the point is too near infinity for float, return std::nullopt";
    EXPECT_EQ(homogeneousDivide(HomogeneousPoint3(0, -1e10f, 0, -1e-30f)), std::nullopt);
}

// Guards against: a NaN in, a NaN out, unannounced.
TEST(Extremes, Task6_NaNNeverEscapesTheDivide) {
    EXPECT_EQ(homogeneousDivide(HomogeneousPoint3(kNaN, 0, 0, 1)), std::nullopt)
        << "a NaN coordinate makes no point: return std::nullopt";
    EXPECT_EQ(homogeneousDivide(HomogeneousPoint3(1, 1, 1, kNaN)), std::nullopt);
    EXPECT_EQ(homogeneousDivide(HomogeneousPoint3(kInf, 0, 0, 1)), std::nullopt);
}

// Guards against: the eye plane. Through the pinhole, (1, 1, 0) is on the eye's own plane
// (w = 0: no image), (1, 1, 1e-30) is seen at (1e30, 1e30, 1), and (1, 1, -1), behind the eye,
// divides to (-1, -1, 1): the divide cannot tell front from back, so a camera clips before it
// (lab 03's near plane).
TEST(Extremes, Task6_PinholeAtAndNearTheEyePlane) {
    EXPECT_EQ(homogeneousDivide(pinhole()(Point3(1, 1, 0))), std::nullopt)
        << "a point in the eye plane has w = 0: no image";
    const std::optional<Point3> near = homogeneousDivide(pinhole()(Point3(1, 1, 1e-30f)));
    ASSERT_TRUE(near.has_value());
    EXPECT_NEAR(near->x() / 1e30f, 1.0f, 1e-6f);
    EXPECT_EQ(homogeneousDivide(pinhole()(Point3(1, 1, -1))), Point3(-1, -1, 1))
        << "negative w divides like any other (the policy in typed_geometry.h)";
}

// Guards against: a vanishing point computed as a huge ordinary point. The direction of the
// lines x = const on the ground, (0, 0, 1, 0), maps through the pinhole to (0, 0, 1, 1): the
// point (0, 0, 1), where they all meet.
TEST(Extremes, Task6_PointsAtInfinityHaveFiniteImages) {
    EXPECT_EQ(homogeneousDivide(pinhole()(HomogeneousPoint3(0, 0, 1, 0))), Point3(0, 0, 1))
        << "a point at infinity (w = 0) is mapped by the whole matrix like any homogeneous point";
    EXPECT_EQ(homogeneousDivide(pinhole()(HomogeneousPoint3(1, 0, 0, 0))), std::nullopt)
        << "a direction parallel to the picture plane stays at infinity";
}

// ---------------------------------------------------------------- nearly singular
// (Tasks 12.3, 12.5, 12.7)

// Guards against: inverting a scaling numerically. scaling(1e-20, 1e-20, 1e-20) has determinant
// 1e-60, which is 0 in float, so a general matrix inverse gives inf and NaN; the reciprocals
// 1/1e-20 are exact to rounding.
TEST(Extremes, Task3_TinyScalingHasAnExactInverse) {
    const AffineTransform3 S = AffineTransform3::scaling(1e-20f, 1e-20f, 1e-20f);
    const float r = 1.0f / 1e-20f;
    EXPECT_EQ(S.inverseMatrix(), glm::mat4(glm::vec4(r, 0, 0, 0), glm::vec4(0, r, 0, 0),
                                           glm::vec4(0, 0, r, 0), glm::vec4(0, 0, 0, 1)))
        << "don't invert the matrix numerically (its determinant underflows to 0 in float): the "
           "inverse of a scaling is the scaling by the reciprocals (§12.3)";
}

// Guards against: a normal lost under a scale that nearly flattens space. S = scaling(1, 1,
// 1e-30) squashes a tilted plane with normal (0.6, 0, 0.8) almost into z = 0, so its normal must
// turn to +z. The inverse transpose gives (0.6, 0, 0.8e30), which normalizes to (7.5e-31, 0, 1);
// M alone would give (0.6, 0, 8e-31), that is +x: wrong. (What we do: the inverse of a basic
// transform is exact, so the inverse transpose is exact too, however near singular.)
TEST(Extremes, Task5_NearlyFlatteningScaleTurnsNormalsToTheFlatAxis) {
    const AffineTransform3 S = AffineTransform3::scaling(1, 1, 1e-30f);
    const Covector3 n = normalize(S(Covector3(0.6f, 0, 0.8f)));
    EXPECT_TRUE(finite(n.coords())) << "normalize overflowed: 0.8e30 squared is beyond float";
    EXPECT_NEAR(n.z(), 1.0f, 1e-6f)
        << "the normal of a nearly flattened surface points along the flattened axis: "
           "transform it by the inverse transpose (§12.7)";
    EXPECT_LT(std::abs(n.x()), 1e-29f);
}

// Guards against: normalizing by sqrt(x^2 + y^2 + z^2) when the squares overflow:
// (1e30, 0, 1e30) has length 1.414e30, but 1e60 is inf in float and n / inf = 0.
TEST(Extremes, Task5_HugeCovectorNormalizesWithoutOverflow) {
    const Covector3 n = normalize(Covector3(1e30f, 0, -1e30f));
    EXPECT_LE(maxDifference(n.coords(), glm::vec3(0.70710678f, 0, -0.70710678f)), 1e-6f)
        << "the squares of 1e30 overflow float: scale by the largest coordinate before squaring "
           "(got "
        << typed::testing::str(n.coords()) << ")";
}

// Guards against: the same at the other end: (3e-30)^2 = 9e-60 underflows to 0, and n / 0 is inf.
TEST(Extremes, Task5_TinyCovectorNormalizesWithoutUnderflow) {
    const Covector3 n = normalize(Covector3(3e-30f, 4e-30f, 0));
    EXPECT_LE(maxDifference(n.coords(), glm::vec3(0.6f, 0.8f, 0)), 1e-6f)
        << "the squares of 3e-30 underflow to 0: scale by the largest coordinate first (got "
        << typed::testing::str(n.coords()) << ")";
}

// Guards against: inverting axes that nearly lie in a plane. The frame (1, 0, 0), (0, 1, 0),
// (1, 1, 1e-6) has Hadamard ratio |det| / (|e1| |e2| |e3|) = 1e-6 / sqrt(2) < kMinHadamardRatio:
// refused (what we do, via fromMatrix). With e3 = (1, 1, 0.01) the ratio is 7e-3: accepted, and
// its inverse gives frame coordinates back to 1e-5.
TEST(Extremes, Task7_NearlyCoplanarAxesAreRefusedNotInverted) {
    Frame3 f{Point3(0, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 0), Vector3(1, 1, 1e-6f)};
    expectThrows<std::domain_error>([&] { frameToWorld(f); }, "singular",
                                    "axes nearly in one plane make no frame: the policy "
                                    "(fromMatrix) refuses them (§12.4)");
    f.e3 = Vector3(1, 1, 0.01f);
    const AffineTransform3 F = frameToWorld(f);
    EXPECT_LE(maxDifference(F.inverse()(F(Point3(0.5f, -2, 3))).coords(), glm::vec3(0.5f, -2, 3)),
              1e-5f);
}

// ---------------------------------------------------------------- large coordinates

// Guards against: computing sum w_i P_i as it is written. With P = (1e7 + 1, 1e7, -1e7),
// Q = (1e7, 1e7 + 2, -1e7 + 1) and weights 1001, -1000, the answer P - 1000 (Q - P) =
// (1e7 + 1001, 1e7 - 2000, -1e7 - 1000) is exact in float; 1001 P is not (1e10 has a float
// spacing of 1024), and the cancellation against 1000 Q leaves an error of hundreds.
TEST(Extremes, Task2_FarFromTheOriginDifferencesKeepPrecision) {
    const Point3 p(1e7f + 1, 1e7f, -1e7f), q(1e7f, 1e7f + 2, -1e7f + 1);
    EXPECT_EQ(affineCombination({p, q}, {1001, -1000}), Point3(10001001, 9998000, -10001000))
        << "far from the origin, compute P0 + sum w_i (P_i - P0): differences of nearby points "
           "are exact, the products w_i P_i are rounded at their own large size and then cancel "
           "(§12.2)";
}

// Guards against: a weight check too strict for rounded weights: three float thirds sum to
// 1.00000003, which must be accepted.
TEST(Extremes, Task2_RoundedWeightsAreAccepted) {
    const float third = 1.0f / 3.0f;
    const Point3 c = affineCombination(
        {Point3(1e6f, 0, 0), Point3(1e6f + 3, 0, 0), Point3(1e6f, 3, 0)}, {third, third, third});
    EXPECT_LE(maxDifference(c.coords(), glm::vec3(1e6f + 1, 1, 0)), 0.07f);
}

// Guards against: computing T(v) as T(p + v) - T(p), which loses a small vector to rounding
// when the translation is huge. A vector is moved by the linear part alone: exactly.
TEST(Extremes, Task4_HugeTranslationsDoNotTouchVectors) {
    const AffineTransform3 T = AffineTransform3::translation(Vector3(1e20f, -1e20f, 1e20f));
    EXPECT_EQ(T(Vector3(1e-3f, 2e-3f, -5e-4f)), Vector3(1e-3f, 2e-3f, -5e-4f))
        << "a vector has w = 0: no translation, not even a rounded one (§12.3)";
    EXPECT_EQ(T(Point3(0, 0, 0)), Point3(1e20f, -1e20f, 1e20f));
}

// ---------------------------------------------------------------- calls that must be refused

TEST(BadInput, Task2_WeightsMustSumToOne) {
    expectThrows<std::invalid_argument>(
        [] {
            affineCombination({Point3(0, 0, 0), Point3(1, 0, 0)}, {0.5f, 0.6f});
        },
        "sum to 1.1",
        "weights summing to 1.1 make the result depend on the origin: refuse them (§12.2)");
}

// 1 p + 1 q is point + point in disguise.
TEST(BadInput, Task2_APlainSumOfPointsIsRefused) {
    expectThrows<std::invalid_argument>(
        [] {
            affineCombination({Point3(1, 2, 3), Point3(4, 5, 6)}, {1, 1});
        },
        "sum to 2",
        "weights 1, 1 are point + point, which the type layer refuses at compile time (§12.2)");
}

TEST(BadInput, Task2_ListsMustMatch) {
    expectThrows<std::invalid_argument>(
        [] {
            affineCombination({Point3(1, 2, 3), Point3(4, 5, 6)}, {1});
        },
        "affineCombination", "two points and one weight");
    expectThrows<std::invalid_argument>([] { affineCombination({}, {}); }, "affineCombination",
                                        "no points at all");
}

TEST(BadInput, Task2_NaNWeightIsRefused) {
    expectThrows<std::invalid_argument>(
        [] {
            affineCombination({Point3(1, 2, 3), Point3(4, 5, 6)}, {kNaN, 1});
        },
        "sum", "a NaN weight sums to NaN, which is not 1");
}

TEST(BadInput, Task3_ScalingWithoutAnInverseIsRefused) {
    const char* why = "a factor of 0 (or one whose reciprocal is not a finite float) leaves the "
                      "scaling without an inverse (§12.3)";
    expectThrows<std::domain_error>([] { AffineTransform3::scaling(1, 0, 1); }, "scaling", why);
    expectThrows<std::domain_error>([] { AffineTransform3::scaling(kNaN, 1, 1); }, "scaling", why);
    expectThrows<std::domain_error>([] { AffineTransform3::scaling(1, 1, kInf); }, "scaling", why);
    expectThrows<std::domain_error>([] { AffineTransform3::scaling(1e-39f, 1, 1); }, "scaling",
                                    why);
}

TEST(BadInput, Task5_ZeroCovectorHasNoDirection) {
    const char* why = "the zero covector has no direction: throw std::domain_error, don't return "
                      "NaN";
    expectThrows<std::domain_error>([] { normalize(Covector3()); }, "normalize", why);
    expectThrows<std::domain_error>([] { normalize(Covector3(kNaN, 1, 0)); }, "normalize", why);
}

TEST(BadInput, Task7_CoplanarPointsAreRefused) {
    const std::array<Point3, 4> flat{Point3(0, 0, 0), Point3(1, 0, 0), Point3(0, 1, 0),
                                     Point3(1, 1, 0)};
    const std::array<Point3, 4> solid{Point3(0, 0, 0), Point3(1, 0, 0), Point3(0, 1, 0),
                                      Point3(0, 0, 1)};
    const char* why = "four coplanar points do not fix an affine map of space (§12.4)";
    expectThrows<std::domain_error>([&] { affineFromPoints(flat, solid); }, "singular", why);
    expectThrows<std::domain_error>([&] { affineFromPoints(solid, flat); }, "singular", why);
    expectThrows<std::domain_error>(
        [] {
            frameToWorld({Point3(0, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 0), Vector3(1, 1, 0)});
        },
        "singular", "axes in one plane make no frame (§12.4)");
}
