// Lab 14-approximations: Extremes, the edges of each format and model, where a straightforward
// formula loses a value, wraps around or divides by zero. Each test's comment names the failure
// it guards against.
#include "support.h"

using namespace approx;
using namespace aptest;

namespace {
const float kInf = std::numeric_limits<float>::infinity();
}

// ---------------------------------------------------------------- Task 14.1

// Guards against: dim light lost to truncation. 8-bit keeps nothing under half a step, 1/510:
// 0.0019 is code 0, but 0.002 (0.51 of a step) must be code 1. Truncating v * 255 would make
// everything under 1/255 black, twice the loss. Of a dim ramp from 0 to 1/255, rounding keeps
// the upper half as code 1.
TEST(Extremes, Task1_DimLightUnderflowsOnlyBelowHalfAStep) {
    EXPECT_EQ(int(encodeUnorm8(0.0019f)), 0) << "0.0019 * 255 = 0.48: nearer code 0 (§14.3.1)";
    EXPECT_EQ(int(encodeUnorm8(0.002f)), 1)
        << "0.002 * 255 = 0.51: nearer code 1; a dim light lost to 0 is truncation, not "
           "rounding (§14.3.1, §14.3.3)";
    EXPECT_EQ(int(encodeUnorm8(0.0039f)), 1) << "0.0039 * 255 = 0.99: code 1 (§14.3.1)";
    int lost = 0;
    for (int i = 0; i < 1000; ++i)
        lost += encodeUnorm8((float(i) + 0.5f) / 1000 / 255) == 0;
    EXPECT_EQ(lost, 500) << "of 1000 dim values evenly from 0 to 1/255, those under 1/510 "
                            "become 0 and the rest code 1; "
                         << lost
                         << " became 0: is v * 255 "
                            "truncated instead of rounded (§14.3.1)?";
}

// Guards against: out-of-range values wrapping round (a cast of 300 to uint8_t is 44, and of
// a NaN or infinity is undefined) instead of being clamped.
TEST(Extremes, Task1_ClampsOutOfRange) {
    const char* hint = "clamp to [0, 1] before rounding (NaN to 0): a buffer cannot hold what "
                       "lies outside its range (§14.3.1, §14.3.3)";
    EXPECT_EQ(int(encodeUnorm8(1.5f)), 255) << hint;
    EXPECT_EQ(int(encodeUnorm8(1.0019f)), 255) << hint;
    EXPECT_EQ(int(encodeUnorm8(1e30f)), 255) << hint;
    EXPECT_EQ(int(encodeUnorm8(kInf)), 255) << hint;
    EXPECT_EQ(int(encodeUnorm8(-0.3f)), 0) << hint;
    EXPECT_EQ(int(encodeUnorm8(-kInf)), 0) << hint;
    EXPECT_EQ(int(encodeUnorm8(std::nanf(""))), 0) << hint;
}

// ---------------------------------------------------------------- Task 14.2

// Guards against: overflow wrapping the exponent (a huge value stored as a small one) or
// clamping it to 65504 (infinity lost). 65504 is the largest half; up to the midpoint 65520
// it rounds down to 65504, from 65520 on it is infinity.
TEST(Extremes, Task2_OverflowPast65504IsInfinity) {
    const char* clamp = "past 65504, a value that rounds beyond the largest half is infinity, "
                        "0x7c00, not 65504 and not a wrapped exponent (§14.3.2)";
    EXPECT_EQ(hex(encodeHalf(65504.0f)), hex(0x7bff)) << "65504 is the largest half (§14.3.2)";
    EXPECT_EQ(hex(encodeHalf(65519.99f)), hex(0x7bff))
        << "65519.99 is nearer 65504 than the next step, 65536: it rounds to 65504 (§14.3.2)";
    for (float v : {65520.0f, 65536.0f, 1e5f, 7e8f, 1e38f, std::numeric_limits<float>::max(), kInf})
        EXPECT_EQ(hex(encodeHalf(v)), hex(0x7c00)) << "encodeHalf(" << v << "): " << clamp;
    EXPECT_EQ(hex(encodeHalf(-1e6f)), hex(0xfc00)) << "-1e6: -infinity. " << clamp;
    EXPECT_EQ(decodeHalf(encodeHalf(1e6f)), kInf) << clamp;
}

// Guards against: flushing values below 2^-14 to zero. A half keeps them as denormals, multiples
// of 2^-24, with ties to even: 2^-25 is halfway between 0 and 2^-24 and goes to 0, 3 2^-25
// goes to 2 2^-24, 1.5 2^-25 is nearer 2^-24. Just under 2^-14 rounds up into the normals.
TEST(Extremes, Task2_DenormalsAreKeptNotFlushed) {
    const char* flush = "below 2^-14 a half is a denormal, a multiple of 2^-24, not 0 (§14.3.2)";
    EXPECT_EQ(hex(encodeHalf(0x1p-24f)), hex(0x0001)) << flush;
    EXPECT_EQ(hex(encodeHalf(1023 * 0x1p-24f)), hex(0x03ff)) << flush;
    EXPECT_EQ(hex(encodeHalf(100 * 0x1p-24f)), hex(100)) << flush;
    EXPECT_EQ(hex(encodeHalf(1.5f * 0x1p-25f)), hex(0x0001))
        << "0.75 of 2^-24 is nearer 2^-24 than 0. " << flush;
    EXPECT_EQ(hex(encodeHalf(0x1p-25f)), hex(0x0000))
        << "2^-25 is a tie between 0 and 2^-24: to the even one, 0 (§14.3.2)";
    EXPECT_EQ(hex(encodeHalf(3 * 0x1p-25f)), hex(0x0002))
        << "1.5 2^-24 is a tie between 1 and 2 times 2^-24: to the even one, 2 (§14.3.2)";
    EXPECT_EQ(hex(encodeHalf(0x1p-26f)), hex(0x0000)) << "a quarter of 2^-24 rounds to 0";
    EXPECT_EQ(hex(encodeHalf(std::nextafter(0x1p-14f, 0.0f))), hex(0x0400))
        << "just under 2^-14 the nearest half is 2^-14, the smallest normal (§14.3.2)";
    EXPECT_EQ(hex(encodeHalf(-0x1p-20f)), hex(0x8010)) << "a negative denormal keeps its sign";
    EXPECT_EQ(decodeHalf(0x0010), 0x1p-20f)
        << "denormal 0x0010 is 16 2^-24 = 2^-20: no hidden 1 (§14.3.2)";
}

// Guards against: rounding by truncation, and ties sent away from zero. 1 + 2^-11 lies halfway
// between 1 and 1 + 2^-10 and goes to the even fraction, 1; 1 + 3 2^-11 goes to 1 + 2^-9
// (fraction 2); 1 + 2^-11 + 2^-20 is past halfway and must round up.
TEST(Extremes, Task2_TiesRoundToEven) {
    const char* hint = "round to nearest, ties to the even fraction (§14.3.2)";
    EXPECT_EQ(hex(encodeHalf(1 + 0x1p-11f)), hex(0x3c00)) << "1 + 2^-11, a tie: " << hint;
    EXPECT_EQ(hex(encodeHalf(1 + 3 * 0x1p-11f)), hex(0x3c02)) << "1 + 3 2^-11, a tie: " << hint;
    EXPECT_EQ(hex(encodeHalf(1 + 0x1p-11f + 0x1p-20f)), hex(0x3c01))
        << "1 + 2^-11 + 2^-20 is past halfway: it rounds up; is the fraction truncated? " << hint;
    EXPECT_EQ(hex(encodeHalf(1 + 0x1p-10f - 0x1p-20f)), hex(0x3c01))
        << "just under 1 + 2^-10: the nearest half is 1 + 2^-10, not 1 (truncation). " << hint;
    EXPECT_EQ(hex(encodeHalf(2 - 0x1p-12f)), hex(0x4000))
        << "just under 2 the nearest half is 2: the carry out of the fraction raises the "
           "exponent. "
        << hint;
}

// Guards against: a NaN turned into infinity (its payload in the low fraction bits, dropped by
// the shift) and a lost sign on zero.
TEST(Extremes, Task2_SignedZeroAndNaN) {
    EXPECT_EQ(hex(encodeHalf(-0.0f)), hex(0x8000)) << "-0 keeps its sign bit (§14.3.2)";
    for (std::uint32_t bits : {0x7fc00000u, 0x7f800001u, 0xff800001u, 0x7fbfffffu}) {
        const std::uint16_t h = encodeHalf(fromBits(bits));
        EXPECT_EQ(hex(h & 0x7fffu), hex(0x7e00))
            << "the float NaN " << hex(bits) << " gave " << hex(h)
            << ": a NaN must stay a NaN (0x7e00), not become infinity when its fraction bits "
               "are shifted away (§14.3.2)";
        EXPECT_EQ(h >> 15, bits >> 31) << "the NaN keeps its sign";
    }
}

// ---------------------------------------------------------------- Task 14.3

// Guards against: a lobe that needs s > 0. s = 0 is the widest lobe, max(0, n . h)^0 = 1:
// f = (k_L + k_G) / pi everywhere above the surface, a second Lambertian term.
TEST(Extremes, Task3_SmoothnessZeroIsTheWidestLobe) {
    Material m;
    m.lambertian = Colour(0.3);
    m.glossy = Colour(0.5);
    m.smoothness = 0;
    const glm::dvec3 n(0, 0, 1);
    for (double t : {0.0, 0.8, 1.5})
        EXPECT_TRUE(near(blinnPhong(m, n, polar(t), polar(1.2, 2.5)), Colour(0.8 / kPi)))
            << "s = 0: (0 + 8) / (8 pi) times 1, so f = (k_L + k_G) / pi (§14.9.3)";
}

// Guards against: overflow or NaN at huge s and at grazing directions. s = 10^6 is a mirror
// in all but name: at the peak f = k_G (10^6 + 8) / (8 pi), finite; 0.01 rad off, cos(0.005)^s
// is e^-12.5. wi and wo at 10^-12 rad above the surface, opposite each other, have a half
// vector of length 10^-12 before it is made unit: still n.
TEST(Extremes, Task3_HugeSmoothnessAndGrazingStayFinite) {
    Material m;
    m.lambertian = Colour(0.0);
    m.glossy = Colour(1.0);
    m.smoothness = 1e6;
    const glm::dvec3 n(0, 0, 1);
    EXPECT_TRUE(near(blinnPhong(m, n, n, n), Colour((1e6 + 8) / (8 * kPi)), 1e-12))
        << "s = 1e6 at the peak: k_G (s + 8) / (8 pi) (§14.9.3)";
    const double off = (1e6 + 8) / (8 * kPi) * std::pow(std::cos(0.005), 1e6);
    EXPECT_TRUE(near(blinnPhong(m, n, polar(0.01), n), Colour(off), 1e-9))
        << "s = 1e6, 0.01 rad from the mirror direction: cos(0.005)^s = e^-12.5 (§14.9.3)";
    m.smoothness = 40;
    const glm::dvec3 wi = glm::normalize(glm::dvec3(1, 0, 1e-12));
    const glm::dvec3 wo = glm::normalize(glm::dvec3(-1, 0, 1e-12));
    const Colour f = blinnPhong(m, n, wi, wo);
    EXPECT_TRUE(finite(f) && near(f, Colour(48 / (8 * kPi)), 1e-9))
        << "wi and wo grazing, opposite: h = n, the peak; got " << str(f)
        << " (normalize wi + wo; §14.9.3)";
}

// ---------------------------------------------------------------- Task 14.4

// Guards against: coverage summing past 1. Adding coverages (a + b) gives 1.8 for two surfaces
// of 0.9 and grows without bound with more; uncorrelated coverage is 0.99 and approaches 1.
TEST(Extremes, Task4_CoverageNeverSumsPast1) {
    EXPECT_NEAR(combineCoverage(0.9, 0.9), 0.99, 1e-15)
        << "two surfaces of 0.9 cover 0.99 of the pixel, not 1.8 (§14.10.2)";
    double c = 0;
    for (int i = 0; i < 1000; ++i) {
        c = combineCoverage(c, 0.3);
        ASSERT_LE(c, 1.0) << "after " << i + 1 << " surfaces of coverage 0.3 the pixel is " << c
                          << " covered: coverage never sums past 1 (§14.10.2)";
    }
    EXPECT_GT(c, 0.999999) << "a thousand surfaces of 0.3 cover the pixel all but entirely";
    EXPECT_EQ(combineCoverage(1.0, 1.0), 1.0) << "two opaque surfaces cover the pixel once";
}

// Guards against: mixing straight and premultiplied colour. Premultiplied colour never exceeds
// alpha; layered over each other 50 times, pixels must keep that, and their alpha must be
// Task 14.4's combined coverage.
TEST(Extremes, Task4_ManyLayersStayPremultiplied) {
    Words words{44u};
    Rgba acc{};
    double coverage = 0;
    for (int i = 0; i < 50; ++i) {
        const double a = 0.2 * words.uniform();
        const Rgba layer{a * words.uniform(), a, a * words.uniform(), a};
        acc = over(acc, layer); // the new layer behind what is there
        coverage = combineCoverage(coverage, a);
        ASSERT_LE(acc.r, acc.a + 1e-12) << "layer " << i << ": premultiplied colour above alpha";
        ASSERT_LE(acc.g, acc.a + 1e-12) << "layer " << i << ": premultiplied colour above alpha";
        ASSERT_NEAR(acc.a, coverage, 1e-12)
            << "over's alpha is front.a + (1 - front.a) back.a, the combined coverage "
               "(§14.10.2)";
    }
    EXPECT_LE(acc.a, 1.0);
}

// ---------------------------------------------------------------- Task 14.5

// Guards against: dividing by r = 0 (NaN) when the light is at the shaded point.
TEST(Extremes, Task5_LightAtThePoint) {
    PointLight light;
    light.position = {1, 2, 3, 1};
    light.power = Colour(50.0);
    const Incident in = illuminate(light, {1, 2, 3});
    EXPECT_TRUE(near(in.biradiance, Colour(0.0)) && near(in.wi, Colour(0.0)) && in.distance == 0)
        << "a light exactly at X sends nothing, no NaN: wi 0, biradiance 0, distance 0; got wi "
        << str(in.wi) << ", biradiance " << str(in.biradiance);
    Material m;
    EXPECT_TRUE(finite(shade(m, {light}, {1, 2, 3}, {0, 0, 1}, {0, 0, 1})))
        << "shading a point a light sits on must not give NaN";
}

// Guards against: a 180-degree cone that loses the direction straight behind its axis. There
// the cosine is -1, and rounding can make the computed dot product a hair below cos(pi) = -1;
// an omni light lights every direction.
TEST(Extremes, Task5_OmniLightsEveryDirection) {
    PointLight light;
    light.position = {0.1, 0.2, 0.3, 1};
    light.power = Colour(10.0);
    light.axis = glm::normalize(glm::dvec3(0.3, -0.7, 0.2));
    light.halfAngleDegrees = 180;
    for (double k : {1.0, 0.37, 2.9, 11.0}) {
        const glm::dvec3 X = glm::dvec3(0.1, 0.2, 0.3) - k * light.axis; // straight behind
        EXPECT_GT(illuminate(light, X).biradiance.x, 0)
            << "a point straight behind an omni light's axis is dark: 180 degrees is every "
               "direction (§14.11.6, §14.11.9)";
    }
}

// Guards against: a falloff on a light at infinity. Far from the origin, 10^8 m, a directional
// light's irradiance is still its own; an omni light 10^8 m away still falls as 1/r^2 without
// underflow.
TEST(Extremes, Task5_FarAway) {
    PointLight sun;
    sun.position = {0.3, 1, -0.2, 0};
    sun.power = Colour(0.8);
    EXPECT_TRUE(near(illuminate(sun, {1e8, 0, -1e8}).biradiance, Colour(0.8)))
        << "a directional light 1e8 m from the origin: its irradiance is unchanged, no "
           "1 / (4 pi r^2) (§14.11.7)";
    PointLight far;
    far.position = {0, 1e8, 0, 1};
    far.power = Colour(4 * kPi * 1e16);
    EXPECT_TRUE(near(illuminate(far, {0, 0, 0}).biradiance, Colour(1.0)))
        << "an omni light 1e8 m away: Phi / (4 pi r^2) = 1 (§14.11.6)";
}

// ---------------------------------------------------------------- Task 14.6

// Guards against: light from a lamp in the surface's own plane (cos = 0, or a hair below after
// rounding) counted, or shading a grazing view gone NaN.
TEST(Extremes, Task6_LightInTheTangentPlane) {
    Material m;
    m.glossy = Colour(0.5);
    m.smoothness = 100;
    PointLight light;
    light.position = {3, 0, 0, 1};
    light.power = Colour(1000.0);
    const Colour L =
        shade(m, {light}, {0, 0, 0}, {0, 1, 0}, glm::normalize(glm::dvec3(-1, 1e-9, 0)));
    EXPECT_TRUE(finite(L) && largest(L) == 0)
        << "a light in the tangent plane: max(0, n . wi) = 0, no light; got " << str(L)
        << " (§14.11.2)";
}
