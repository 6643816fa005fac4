// Hidden variants of lab 14-approximations (instructor only: left out of the student release).
// Other values, materials, pixels and lights than the visible tests use, so a submission that
// special-cases the visible cases loses these points. Everything they need is in this file
// (the grader runs them without the hidden/ folder).
#include "../support.h"

using namespace approx;
using namespace aptest;

namespace {
const char* kHint = "a hidden variant: check the task against other inputs than the visible tests";
}

// 0.3 * 255 = 76.5 and 0.3f is a hair over 0.3: code 77. 0.2 * 255 = 51; 0.0021 * 255 =
// 0.5355 is code 1; 0.999 * 255 = 254.745 is 255.
TEST(Hidden, Task1_OtherValues) {
    EXPECT_EQ(int(encodeUnorm8(0.3f)), 77) << kHint;
    EXPECT_EQ(int(encodeUnorm8(0.2f)), 51) << kHint;
    EXPECT_EQ(int(encodeUnorm8(0.0021f)), 1) << kHint;
    EXPECT_EQ(int(encodeUnorm8(0.999f)), 255) << kHint;
    EXPECT_EQ(int(encodeUnorm8(-1e-30f)), 0) << kHint;
    EXPECT_EQ(decodeUnorm8(200), 200.0f / 255.0f) << kHint;
}

// Imath on another stream of floats, concentrated where halves are delicate: around the
// denormal boundary 2^-14, near 65504, and near 1.
TEST(Hidden, Task2_OtherFloats) {
    Words words{20140u};
    for (int i = 0; i < 30000; ++i) {
        const float centres[3] = {0x1p-14f, 65504.0f, 1.0f};
        const float c = centres[i % 3];
        const float v = c * float(1 + (words.uniform() - 0.5) * 0.01) * (i % 2 ? 1.0f : -1.0f);
        ASSERT_EQ(hex(encodeHalf(v)), hex(imathEncode(v)))
            << "encodeHalf(" << v << ") against Imath's half. " << kHint;
    }
    EXPECT_EQ(decodeHalf(0x5640), 100.0f) << kHint;
    EXPECT_EQ(decodeHalf(0x8200), -0x1p-15f) << kHint;
}

// k_L = 0.2, k_G = 0.6, s = 7, wi 0.5 rad and wo 0.9 rad from n in planes a quarter turn apart:
// f against the formula with h computed here.
TEST(Hidden, Task3_OtherMaterial) {
    Material m;
    m.lambertian = {0.2, 0.1, 0.05};
    m.glossy = {0.6, 0.6, 0.3};
    m.smoothness = 7;
    const glm::dvec3 n(0, 0, 1), wi = polar(0.5, 0.3), wo = polar(0.9, 0.3 + kPi / 2);
    const glm::dvec3 h = (wi + wo) / glm::length(wi + wo);
    const Colour want = m.lambertian / kPi + m.glossy * (15 / (8 * kPi)) * std::pow(h.z, 7.0);
    EXPECT_TRUE(near(blinnPhong(m, n, wi, wo), want)) << kHint;
    // A tilted normal: the same configuration rotated.
    const glm::dvec3 n2 = glm::normalize(glm::dvec3(1, 1, 0));
    EXPECT_TRUE(near(blinnPhong(m, n2, n2, n2), m.lambertian / kPi + m.glossy * (15 / (8 * kPi))))
        << kHint;
    m.smoothness = 500;
    m.lambertian = Colour(0.0);
    m.glossy = Colour(1.0);
    const double a = albedo(m, polar(0.4)).x;
    EXPECT_GT(a, 0.8) << "s = 500, wo 0.4 rad from n: the lobe keeps its energy. " << kHint;
    EXPECT_LT(a, 1.2) << kHint;
}

TEST(Hidden, Task4_OtherPixels) {
    EXPECT_NEAR(combineCoverage(0.25, 0.4), 0.55, 1e-15) << kHint;
    EXPECT_TRUE(near(blend({0.2, 0.4, 0.6}, 0.6, {1, 1, 1}), {0.52, 0.64, 0.76})) << kHint;
    // (0.1, 0.2, 0.3, 0.4) over (0.5, 0.5, 0.5, 0.5): + 0.6 (0.5, 0.5, 0.5, 0.5).
    const Rgba o = over({0.1, 0.2, 0.3, 0.4}, {0.5, 0.5, 0.5, 0.5});
    EXPECT_TRUE(near({o.r, o.g, o.b}, {0.4, 0.5, 0.6}) && std::fabs(o.a - 0.7) < 1e-15) << kHint;
}

// A spot of 45 degrees pointing along -z from (0, 0, 4, 2) = (0, 0, 2); a light in a lights
// file parsed here; a directional light from below the horizon.
TEST(Hidden, Task5_OtherLights) {
    PointLight spot;
    spot.position = {0, 0, 4, 2};
    spot.axis = {0, 0, -1};
    spot.halfAngleDegrees = 45;
    spot.power = Colour(16 * kPi);
    const Incident on = illuminate(spot, {0, 0, 0});
    EXPECT_TRUE(near(on.biradiance, Colour(1.0)) && near(on.wi, {0, 0, 1})) << kHint;
    EXPECT_TRUE(near(illuminate(spot, {1.9, 0, 0}).biradiance, Colour(16 * kPi / (4 * kPi * 7.61))))
        << "43.5 degrees off a 45-degree cone: lit. " << kHint;
    EXPECT_TRUE(near(illuminate(spot, {2.1, 0, 0}).biradiance, Colour(0.0)))
        << "46.4 degrees off a 45-degree cone: dark. " << kHint;
    const std::vector<PointLight> parsed = parseLights(
        "spot 0 5 0  0 -1 0  10  100 100 100\ndirectional 0 0 1  0.5 0.5 0.5\n", "hidden.txt");
    ASSERT_EQ(parsed.size(), 2u);
    const double t = 9.5 * kPi / 180; // just inside the 10-degree cone
    EXPECT_GT(illuminate(parsed[0], {5 * std::tan(t), 0, 0}).biradiance.x, 0) << kHint;
    EXPECT_EQ(illuminate(parsed[0], {5 * std::tan(10.5 * kPi / 180), 0, 0}).biradiance.x, 0)
        << kHint;
    EXPECT_TRUE(near(illuminate(parsed[1], {7, 7, 7}).biradiance, Colour(0.5))) << kHint;
}

// Two lights on a glossy surface against the sum worked out here.
TEST(Hidden, Task6_OtherLights) {
    Material m;
    m.lambertian = Colour(0.4);
    m.glossy = Colour(0.2);
    m.smoothness = 30;
    PointLight a, sun;
    a.position = {0, 4, 3, 1};
    a.power = Colour(200.0);
    sun.position = {0, 1, 0, 0};
    sun.power = Colour(0.3);
    const glm::dvec3 n(0, 1, 0), wo = glm::normalize(glm::dvec3(0, 1, -1));
    const glm::dvec3 wa(0, 0.8, 0.6);
    const auto f = [&](const glm::dvec3& wi) {
        const glm::dvec3 h = (wi + wo) / glm::length(wi + wo);
        return 0.4 / kPi + 0.2 * (38 / (8 * kPi)) * std::pow(h.y, 30.0);
    };
    const double want = f(wa) * 200 / (4 * kPi * 25) * 0.8 + f(n) * 0.3;
    EXPECT_TRUE(near(shade(m, {a, sun}, {0, 0, 0}, n, wo), Colour(want))) << kHint;
}
