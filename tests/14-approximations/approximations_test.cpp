// Lab 14-approximations: Unit tests (each task against values worked out in the comments) and
// Images (the light scene and the banding ramp through the student's functions, against
// references made by the solution). The checks against Imath and OpenImageIO are in
// reference_test.cpp, the edges of each format and model in extremes_test.cpp.
// Test names carry the task id (Task2_ = Task 14.2).
#include "support.h"

using namespace approx;
using namespace aptest;

// ---------------------------------------------------------------- Task 14.1

// Code k is k / 255, so encoding k / 255 gives k back, and decoding is the division itself.
TEST(Unit, Task1_EveryCodeRoundTrips) {
    for (int k = 0; k < 256; ++k) {
        ASSERT_EQ(int(encodeUnorm8(float(k) / 255.0f)), k)
            << "k / 255 must encode as code k: round v * 255 to the nearest integer (§14.3.1)";
        ASSERT_EQ(decodeUnorm8(std::uint8_t(k)), float(k) / 255.0f)
            << "code " << k << " stands for " << k << " / 255 (§14.3.1)";
    }
}

// A value 0.49 of a step above code k is nearer k; 0.51 of a step above is nearer k + 1.
TEST(Unit, Task1_RoundsToTheNearestCode) {
    for (int k = 0; k < 255; ++k) {
        const float below = (float(k) + 0.49f) / 255.0f, above = (float(k) + 0.51f) / 255.0f;
        ASSERT_EQ(int(encodeUnorm8(below)), k)
            << "(k + 0.49) / 255 for k = " << k << ": the nearest code is k (§14.3.1)";
        ASSERT_EQ(int(encodeUnorm8(above)), k + 1)
            << "(k + 0.51) / 255 for k = " << k << " gave " << int(encodeUnorm8(above))
            << ": it rounds down. Is v * 255 truncated (a plain cast) instead of rounded to the "
               "nearest code (std::round)? Truncation darkens every value by half a step on "
               "average (§14.3.1, §14.3.3)";
    }
}

// ---------------------------------------------------------------- Task 14.2

// Patterns worked out by hand: 1 = 2^0 is exponent field 15 (0x3c00); 0.5 is 14 (0x3800);
// -2 sets the sign (0xc000); 65504 = 2^15 (1 + 1023/1024) is 0x7bff; 2^-14, the smallest normal,
// 0x0400; 2^-24, the smallest denormal, 0x0001; pi = 2 (1 + 584.6/1024) rounds to 585, 0x4248;
// 0.1 = 2^-4 (1 + 614.4/1024) rounds to 614, 0x2e66; 1/3 = 2^-2 (1 + 341.33/1024), 0x3555.
TEST(Unit, Task2_KnownPatterns) {
    const struct {
        float value;
        unsigned bits;
    } cases[] = {{1.0f, 0x3c00},     {0.5f, 0x3800},     {-2.0f, 0xc000},       {65504.0f, 0x7bff},
                 {0x1p-14f, 0x0400}, {0x1p-24f, 0x0001}, {3.14159265f, 0x4248}, {0.1f, 0x2e66},
                 {1.0f / 3, 0x3555}, {0.0f, 0x0000},     {1.5f, 0x3e00},        {-0.25f, 0xb400}};
    for (const auto& c : cases)
        EXPECT_EQ(hex(encodeHalf(c.value)), hex(c.bits))
            << "encodeHalf(" << c.value << "): 1 sign bit, 5 exponent bits (bias 15), 10 "
            << "fraction bits, rounded to the nearest (§14.3.2)";
}

TEST(Unit, Task2_DecodesKnownPatterns) {
    const char* hint = "exponent field e in 1..30: 2^(e - 15) (1 + f / 1024); e = 0: "
                       "2^-14 (f / 1024); e = 31: infinity or NaN (§14.3.2)";
    EXPECT_EQ(decodeHalf(0x3c00), 1.0f) << hint;
    EXPECT_EQ(decodeHalf(0xc000), -2.0f) << hint;
    EXPECT_EQ(decodeHalf(0x7bff), 65504.0f) << hint;
    EXPECT_EQ(decodeHalf(0x0400), 0x1p-14f) << hint;
    EXPECT_EQ(decodeHalf(0x03ff), 1023 * 0x1p-24f)
        << "a denormal has no hidden 1: 2^-14 (f / 1024). " << hint;
    EXPECT_EQ(decodeHalf(0x0001), 0x1p-24f) << hint;
    EXPECT_EQ(decodeHalf(0x7c00), std::numeric_limits<float>::infinity()) << hint;
    EXPECT_EQ(decodeHalf(0xfc00), -std::numeric_limits<float>::infinity()) << hint;
    EXPECT_TRUE(std::isnan(decodeHalf(0x7e00))) << hint;
    EXPECT_TRUE(std::signbit(decodeHalf(0x8000)) && decodeHalf(0x8000) == 0)
        << "0x8000 is -0: the sign bit alone. " << hint;
}

// Every half is exact in a float (11 significant bits against 24), so decoding then encoding
// gives every non-NaN pattern back.
TEST(Unit, Task2_EveryHalfRoundTrips) {
    for (unsigned h = 0; h < 65536; ++h) {
        if ((h & 0x7c00u) == 0x7c00u && (h & 0x3ffu)) continue; // NaN
        const float v = decodeHalf(std::uint16_t(h));
        ASSERT_EQ(hex(encodeHalf(v)), hex(h))
            << "decodeHalf(" << hex(h) << ") = " << v
            << " and back: a half is exact in a float, so the pattern must come back (§14.3.2)";
    }
}

// ---------------------------------------------------------------- Task 14.3

// With k_G = 0 only the Lambertian term is left, k_L / pi for every pair of directions above.
TEST(Unit, Task3_LambertianIsReflectanceOverPi) {
    Material m;
    m.lambertian = {0.5, 0.25, 1.0};
    m.glossy = Colour(0.0);
    const glm::dvec3 n(0, 0, 1);
    for (double ti : {0.0, 0.4, 1.2})
        for (double to : {0.1, 0.9, 1.5})
            EXPECT_TRUE(near(blinnPhong(m, n, polar(ti), polar(to, 2.0)), m.lambertian / kPi))
                << "Lambertian: f = k_L / pi, whatever the directions (§14.9.2)";
}

// At the mirror configuration h = n, so the lobe is at its peak: k_G (s + 8) / (8 pi).
TEST(Unit, Task3_PeakOfTheLobe) {
    Material m;
    m.lambertian = Colour(0.0);
    m.glossy = {1.0, 0.5, 0.25};
    m.smoothness = 64;
    const glm::dvec3 n(0, 0, 1);
    const Colour peak = m.glossy * (72 / (8 * kPi));
    EXPECT_TRUE(near(blinnPhong(m, n, n, n), peak))
        << "wi = wo = n: the peak k_G (s + 8) / (8 pi) of the normalized lobe (§14.9.3)";
    EXPECT_TRUE(near(blinnPhong(m, n, polar(0.7), polar(0.7, kPi)), peak))
        << "wi and wo mirrored about n: h = n, the peak again (§14.9.3)";
}

// wi 0.6 rad from n, wo 0.2 rad on the other side: h bisects them, 0.2 rad from n on wi's
// side, so f = k_G (s + 8) / (8 pi) cos(0.2)^s. The Phong lobe (the mirror direction against
// wo) would give cos(0.4)^s instead.
TEST(Unit, Task3_HalfVectorLobe) {
    Material m;
    m.lambertian = Colour(0.0);
    m.glossy = Colour(1.0);
    m.smoothness = 20;
    const glm::dvec3 n(0, 0, 1);
    const double want = 28 / (8 * kPi) * std::pow(std::cos(0.2), 20);
    EXPECT_TRUE(near(blinnPhong(m, n, polar(0.6), polar(0.2, kPi)), Colour(want)))
        << "the lobe is max(0, n . h)^s with h = (wi + wo) / |wi + wo|, the half vector; is h "
           "normalized, and is it the half vector rather than the mirror direction (§14.9.3)?";
    EXPECT_TRUE(near(blinnPhong(m, n, polar(0.2, kPi), polar(0.6)), Colour(want)))
        << "swap wi and wo: the same value (a BSDF is reciprocal, §14.9.1)";
}

TEST(Unit, Task3_BelowTheSurfaceIsBlack) {
    Material m;
    m.glossy = Colour(0.5);
    const glm::dvec3 n(0, 0, 1);
    EXPECT_TRUE(near(blinnPhong(m, n, polar(1.7), polar(0.3)), Colour(0.0)))
        << "light from below the surface (n . wi < 0) scatters nothing here (§14.9.1)";
    EXPECT_TRUE(near(blinnPhong(m, n, polar(0.3), polar(2.5)), Colour(0.0)))
        << "an eye below the surface (n . wo < 0) sees nothing of it (§14.9.1)";
}

// The point of the (s + 8) / (8 pi) factor: the directional albedo (the share of light from
// straight above that the lobe reflects, support.h's midpoint rule) stays near k_G whatever
// s, from a wide lobe to a sharp one (§14.9.3). For large s the lobe is about a Gaussian of
// width sqrt(8 / s) in theta_i and the albedo tends to (s + 8) / s k_G; without the factor it
// would fall as 8 pi / s.
TEST(Unit, Task3_GlossyLobeKeepsItsEnergy) {
    Material m;
    m.lambertian = Colour(0.0);
    m.glossy = Colour(1.0);
    for (double s : {1.0, 16.0, 256.0, 2048.0}) {
        m.smoothness = s;
        const double a = albedo(m, {0, 0, 1}).x;
        EXPECT_GT(a, 0.85) << "s = " << s << ": the lobe reflects " << a
                           << " of the light from straight above, not about k_G = 1: is the "
                              "normalization (s + 8) / (8 pi) missing, or pi / 8 upside down "
                              "(§14.9.3)?";
        EXPECT_LT(a, 1.15) << "s = " << s << ": the lobe reflects " << a
                           << " of the light, far more than k_G = 1: is the normalization "
                              "(s + 8) / (8 pi), not (s + 8) / 8 or (s + 8) / pi (§14.9.3)?";
    }
}

// ---------------------------------------------------------------- Task 14.4

TEST(Unit, Task4_CoverageOfUncorrelatedSurfaces) {
    const char* hint = "uncorrelated coverage: each covers its share of what the other leaves, "
                       "1 - (1 - a)(1 - b) (§14.10.2)";
    EXPECT_NEAR(combineCoverage(0.5, 0.5), 0.75, 1e-15) << hint;
    EXPECT_NEAR(combineCoverage(0.3, 0.0), 0.3, 1e-15) << hint;
    EXPECT_NEAR(combineCoverage(0.0, 0.3), 0.3, 1e-15) << hint;
    EXPECT_NEAR(combineCoverage(1.0, 0.4), 1.0, 1e-15) << hint;
    EXPECT_NEAR(combineCoverage(0.2, 0.6), 0.68, 1e-15) << hint;
}

TEST(Unit, Task4_BlendInterpolates) {
    const Colour front(1.0, 0.5, 0.0), back(0.0, 0.25, 1.0);
    const char* hint = "blending: alpha front + (1 - alpha) back (§14.10.1)";
    EXPECT_TRUE(near(blend(front, 0, back), back)) << "alpha 0 shows the back. " << hint;
    EXPECT_TRUE(near(blend(front, 1, back), front)) << "alpha 1 shows the front. " << hint;
    EXPECT_TRUE(near(blend(front, 0.25, back), {0.25, 0.3125, 0.75})) << hint;
}

TEST(Unit, Task4_OverOfOpaqueAndClear) {
    const Rgba back{0.2, 0.3, 0.4, 1.0};
    const Rgba opaque{0.9, 0.1, 0.5, 1.0};
    const Rgba o = over(opaque, back);
    EXPECT_TRUE(near({o.r, o.g, o.b}, {0.9, 0.1, 0.5}) && std::fabs(o.a - 1) < 1e-15)
        << "an opaque front hides the back (§14.10.2)";
    const Rgba c = over(Rgba{}, back);
    EXPECT_TRUE(near({c.r, c.g, c.b}, {0.2, 0.3, 0.4}) && std::fabs(c.a - 1) < 1e-15)
        << "a clear front (alpha 0, premultiplied colour 0) shows the back unchanged (§14.10.2)";
    // Half a red pixel over half a blue one, premultiplied: (0.5, 0, 0, 0.5) over
    // (0, 0, 0.5, 0.5) = (0.5, 0, 0.25, 0.75).
    const Rgba h = over({0.5, 0, 0, 0.5}, {0, 0, 0.5, 0.5});
    EXPECT_TRUE(near({h.r, h.g, h.b}, {0.5, 0.0, 0.25}) && std::fabs(h.a - 0.75) < 1e-15)
        << "premultiplied over: front + (1 - front.a) back, alpha too; got (" << h.r << ", " << h.g
        << ", " << h.b << ", " << h.a << ") (§14.10.2)";
}

// ---------------------------------------------------------------- Task 14.5

// An omni light of power 4 pi 9 W, 3 m above X: E = Phi / (4 pi r^2) = 1 W/m^2.
TEST(Unit, Task5_OmniInverseSquare) {
    PointLight light;
    light.position = {0, 3, 0, 1};
    light.power = Colour(4 * kPi * 9);
    const Incident a = illuminate(light, {0, 0, 0});
    EXPECT_TRUE(near(a.biradiance, Colour(1.0)))
        << "biradiance Phi / (4 pi r^2) at r = 3 m; got " << str(a.biradiance) << " (§14.11.6)";
    EXPECT_TRUE(near(a.wi, {0, 1, 0})) << "wi is the unit vector from X towards the light";
    EXPECT_NEAR(a.distance, 3, 1e-12);
    // From (0, -1, 3) the light is at distance 5 (a 3-4-5 triangle): E = 9 / 25.
    const Incident b = illuminate(light, {0, -1, 3});
    EXPECT_TRUE(near(b.biradiance, Colour(9.0 / 25)))
        << "at r = 5 m, E = Phi / (4 pi r^2): the inverse square; got " << str(b.biradiance)
        << " (§14.11.6)";
    EXPECT_TRUE(near(b.wi, {0, 0.8, -0.6})) << "wi from X towards the light, unit";
    EXPECT_NEAR(b.distance, 5, 1e-12);
}

// (0, 6, 0, 2) is the point (0, 3, 0): homogeneous coordinates divide by w (§14.11.9).
TEST(Unit, Task5_HomogeneousPointDividesByW) {
    PointLight a, b;
    a.position = {0, 3, 0, 1};
    b.position = {0, 6, 0, 2};
    a.power = b.power = Colour(10.0);
    const Incident ia = illuminate(a, {1, 0, 0}), ib = illuminate(b, {1, 0, 0});
    EXPECT_TRUE(near(ib.biradiance, ia.biradiance) && near(ib.wi, ia.wi))
        << "position (x, y, z, w) with w > 0 is the point (x, y, z) / w (§14.11.9)";
}

// A spot at the origin pointing down (0, -1, 0) with a 30-degree half-angle: a point 29 degrees
// off the axis is lit as an omni light of the same power would light it, one 31 degrees off is
// dark. Were the 30 taken as radians, cos(30) = 0.154 would make a cone of 81 degrees.
TEST(Unit, Task5_SpotConeIsInDegrees) {
    PointLight spot;
    spot.position = {0, 0, 0, 1};
    spot.axis = {0, -1, 0};
    spot.halfAngleDegrees = 30;
    spot.power = Colour(100.0);
    PointLight omni = spot;
    omni.halfAngleDegrees = 180;
    auto at = [](double degrees) {
        const double t = degrees * kPi / 180;
        return glm::dvec3(2 * std::sin(t), -2 * std::cos(t), 0);
    };
    EXPECT_TRUE(near(illuminate(spot, at(29)).biradiance, illuminate(omni, at(29)).biradiance))
        << "29 degrees off the axis of a 30-degree cone: lit, as the omni light lights it "
           "(§14.11.8)";
    EXPECT_TRUE(near(illuminate(spot, at(31)).biradiance, Colour(0.0)))
        << "31 degrees off the axis of a 30-degree cone is lit: is the half-angle used as "
           "radians? The cone test compares cosines, cos(degrees pi / 180) (§14.11.8)";
    EXPECT_TRUE(near(illuminate(spot, at(150)).biradiance, Colour(0.0)))
        << "behind the spot: dark (§14.11.8)";
    const Incident out = illuminate(spot, at(31));
    EXPECT_NEAR(out.distance, 2, 1e-12) << "outside the cone, wi and the distance are still true";
}

// A directional light (w = 0) is at infinity: the same direction and irradiance everywhere.
TEST(Unit, Task5_DirectionalHasNoFalloff) {
    PointLight sun;
    sun.position = {0, 2, 0, 0}; // towards +y; not unit on purpose
    sun.power = {0.5, 0.6, 0.7};
    for (const glm::dvec3& X :
         std::vector<glm::dvec3>{{0, 0, 0}, {100, -50, 3}, {0, 1.9, 0}, {-3e4, 2e4, 1}}) {
        const Incident in = illuminate(sun, X);
        EXPECT_TRUE(near(in.biradiance, sun.power))
            << "at " << str(X) << " got " << str(in.biradiance)
            << ": a directional light has no falloff, its irradiance is the same everywhere; "
               "1 / (4 pi r^2) is for lights at a finite distance only (§14.11.7, §14.11.9)";
        EXPECT_TRUE(near(in.wi, {0, 1, 0})) << "wi is the light's direction, made unit (§14.11.7)";
        EXPECT_TRUE(std::isinf(in.distance)) << "a light at infinity: distance infinity";
    }
}

// ---------------------------------------------------------------- Task 14.6

// An omni light 2 m above a Lambertian floor: E = Phi / (16 pi), L = k_L / pi E. From 2 m up
// and 2 m aside the light is at r^2 = 8 at 45 degrees: L = k_L / pi Phi / (32 pi) cos 45.
TEST(Unit, Task6_OmniOverALambertianFloor) {
    Material m;
    m.lambertian = {0.5, 0.4, 0.3};
    m.glossy = Colour(0.0);
    PointLight light;
    light.position = {0, 2, 0, 1};
    light.power = Colour(100.0);
    const glm::dvec3 n(0, 1, 0), wo = glm::normalize(glm::dvec3(0, 1, 1));
    EXPECT_TRUE(near(shade(m, {light}, {0, 0, 0}, n, wo), m.lambertian / kPi * (100 / (16 * kPi))))
        << "L = f biradiance cos(theta_i): k_L / pi times Phi / (4 pi r^2) times 1 (§14.9.2, "
           "§14.11.2)";
    EXPECT_TRUE(near(shade(m, {light}, {2, 0, 0}, n, wo),
                     m.lambertian / kPi * (100 / (32 * kPi)) * std::sqrt(0.5)))
        << "at 45 degrees: the cosine max(0, n . wi) = 0.707 belongs in the sum (§14.11.2)";
}

TEST(Unit, Task6_SumsOverTheLights) {
    Material m;
    m.glossy = Colour(0.3);
    m.smoothness = 12;
    PointLight a, b, c;
    a.position = {1, 2, 0.5, 1};
    a.power = {50, 40, 30};
    b.position = {-0.3, 1, 0.2, 0};
    b.power = {0.2, 0.3, 0.4};
    c.position = {0, 3, 0, 1};
    c.axis = glm::normalize(glm::dvec3(0.1, -1, 0));
    c.halfAngleDegrees = 25;
    c.power = Colour(300.0);
    const glm::dvec3 X(0.2, 0, -0.1), n(0, 1, 0), wo = glm::normalize(glm::dvec3(0.3, 1, 0.8));
    const Colour sum = shade(m, {a}, X, n, wo) + shade(m, {b}, X, n, wo) + shade(m, {c}, X, n, wo);
    EXPECT_TRUE(near(shade(m, {a, b, c}, X, n, wo), sum))
        << "direct light is the sum over the lights of each one's contribution (§14.11.2)";
    EXPECT_GT(largest(sum), 0) << "these lights all reach X";
}

TEST(Unit, Task6_NoLightFromBelow) {
    Material m;
    PointLight below;
    below.position = {0, -1, 0, 1};
    below.power = Colour(100.0);
    EXPECT_TRUE(near(shade(m, {below}, {0, 0, 0}, {0, 1, 0}, {0, 1, 0}), Colour(0.0)))
        << "a light below the surface: max(0, n . wi) is 0, no light (§14.11.2)";
}

// ---------------------------------------------------------------- Images
//
// The scene's pictures need the BSDF (14.3), the lights (14.5) and the shading (14.6): they are
// Task 14.6's checks, the last task they need, so that 14.3's and 14.5's points never wait on
// a later task. The banding picture needs 14.1 and 14.2 only.

TEST(Images, Task6_AllLights) {
    cg::testing::expectMatchesReference("lights", lightsPicture(dataLights("lights.txt")),
                                        kPictureHint);
}

TEST(Images, Task6_OmniLight) {
    cg::testing::expectMatchesReference(
        "omni", lightsPicture(ofKind(dataLights("lights.txt"), LightKind::Omni)),
        std::string("The warm light alone, up on the left: bright near it, fading with the "
                    "square of the distance. ") +
            kPictureHint);
}

TEST(Images, Task6_SpotLight) {
    cg::testing::expectMatchesReference(
        "spot", lightsPicture(ofKind(dataLights("lights.txt"), LightKind::Spot)),
        std::string("The spot alone: a sharp-edged pool of light, 18 degrees around its axis, "
                    "on the sphere's right and the floor beside it. ") +
            kPictureHint);
}

TEST(Images, Task6_DirectionalLight) {
    cg::testing::expectMatchesReference(
        "directional", lightsPicture(ofKind(dataLights("lights.txt"), LightKind::Directional)),
        std::string("The bluish sun alone: the floor evenly lit, front to back. ") + kPictureHint);
}

// The same lights on a nearly matte sphere and on a sharp one: the normalization keeps the
// sharp highlight small and bright.
TEST(Images, Task6_HighlightsBySmoothness) {
    const std::vector<PointLight> lights = dataLights("lights.txt");
    cg::testing::expectMatchesReference("smoothness-4", lightsPicture(lights, 4),
                                        std::string("s = 4: a broad, dim sheen. ") + kPictureHint);
    cg::testing::expectMatchesReference(
        "smoothness-1024", lightsPicture(lights, 1024),
        std::string("s = 1024: tiny highlights, brighter than white. ") + kPictureHint);
}

TEST(Images, Task2_BandingPicture) {
    cg::testing::expectMatchesReference(
        "banding", bandingPicture(256, 96),
        "A dim ramp shown 32 times brighter: in 8-bit (top) it is a few flat steps, in half "
        "(middle) and float (bottom) smooth. Steps in the middle band: the half's fraction "
        "bits or denormals (Task 14.2, §14.3.2); too few or too many steps on top: rounding "
        "(Task 14.1, §14.3.1).");
}
