// Lab 20-texturing: the edges of the input domain (Extremes: coordinates of 1e6, derivatives of 0
// and huge, non-power-of-two and one-texel textures, noise far from the origin) and the refusals
// of bad arguments (BadInput). Each test names the failure it guards against. Expected values
// are worked in the comments or computed independently.
#include "support.h"

using namespace texturingtest;

// ---------------------------------------------------------------- Task 20.1

// Guards against: the texel coordinate u w formed in float. A float near 1e6 is a multiple of
// 1/16; times w = 200 in float it rounds to a multiple of 16, whole texels off. In double the
// product of a 24-bit float and an 8-bit int is exact, so floor(double(u) w) mod w is the true
// texel (the expected value below); the float product is shown to differ, so the test bites.
TEST(Extremes, Task1_HugeCoordinatesOnANonPowerOfTwoTexture) {
    cg::Grid g(200, 1);
    for (int i = 0; i < 200; ++i)
        g.at(i, 0) = i;
    // For the record (not a check: a later OpenImageIO may form it in double), what its
    // TextureSystem reads there: 2.4.7 reads texels 64, 16, 136, 136 for 62, 12, 137, 137.
    const OiioTexture oiio = makeOiioTexture(g, "huge200");
    int floatWrong = 0;
    for (float u : {1.0e6f + 0.3125f, 1.0e6f + 0.0625f, -1.0e6f - 0.3125f, 999999.6875f}) {
        std::printf("  u = %.4f on 200 texels: texel %ld; OpenImageIO's TextureSystem reads %g\n",
                    double(u), ((long(std::floor(double(u) * 200)) % 200) + 200) % 200,
                    oiioLookup(oiio, OiioMode::Closest, {u, 0.5f}, Derivatives{}, Border::Wrap));
        const double exact = double(u) * 200; // exact: 24 bits times 8 bits
        const long want = ((long(std::floor(exact)) % 200) + 200) % 200;
        const long inFloat = ((long(std::floor(u * 200.0f)) % 200) + 200) % 200;
        floatWrong += inFloat != want;
        const double got = nearest(g, {u, 0.5f}, Border::Wrap);
        EXPECT_EQ(got, double(want))
            << "u = " << u << " on 200 texels is texel " << want << " (u w = " << exact << "), got "
            << got
            << (got == double(inFloat) ? ": u w formed in float, which rounds to a multiple of 16 "
                                         "near 2e8; form it in double (texture.h, Task 20.1)"
                                       : " (Task 20.1: floor(u w) through the border mode)");
        const TexelSpan s = texelSpan(u, 200);
        EXPECT_NEAR(double(s.first) + s.frac, exact - 0.5, 1e-6)
            << "texelSpan of u = " << u << ": x = u w - 1/2 in double (texture.h, Task 20.1)";
    }
    EXPECT_GT(floatWrong, 0) << "the test's own check: float should fail here";
}

// Guards against: a wrap that takes one period off instead of the remainder, and the sign of
// C++'s % for coordinates far on the negative side (1e5 periods to the left).
TEST(Extremes, Task1_FarNegativeCoordinatesWrap) {
    const cg::Grid g = randomTexture(8, 8, 2101);
    for (float u : {-100000.3f, -3.9f, 77.2f})
        for (Border b : {Border::Wrap, Border::Mirror}) {
            const double x = double(u) * 8;
            const long i = cg::borderIndex(long(std::floor(x)), 8, b);
            EXPECT_EQ(nearest(g, {u, 0.3f}, b), g.at(int(i), 2))
                << cg::borderName(b) << ", u = " << u
                << ": any number of periods away, by cg::borderIndex on floor(u w) (§20.1)";
        }
}

// ---------------------------------------------------------------- Task 20.3

// Guards against: a loop that stops at the first axis of 1 or divides it to 0; a 1 x 1 texture
// is its own pyramid.
TEST(Extremes, Task3_OneTexelAndThinTextures) {
    EXPECT_EQ(mipPyramid(cg::Grid(1, 1, 0.5)).size(), 1u) << "1 x 1 is already the top (§17.6)";
    const Pyramid wide = mipPyramid(cg::Grid(8, 1, 0.5));
    ASSERT_EQ(wide.size(), 4u) << "8 x 1, 4 x 1, 2 x 1, 1 x 1: an axis of 1 stays 1 (§17.6)";
    EXPECT_EQ(wide[3].width, 1);
    const Pyramid tall = mipPyramid(cg::Grid(1, 5, 0.25));
    ASSERT_EQ(tall.size(), 3u) << "1 x 5, 1 x 2, 1 x 1 (§17.6)";
    EXPECT_NEAR(tall[2].at(0, 0), 0.25, 1e-15) << "a constant stays constant (§17.6)";
}

// ---------------------------------------------------------------- Task 20.4

// Guards against: log2 of a zero footprint (-inf, a level of INT_MIN) and division by it.
TEST(Extremes, Task4_ZeroDerivativesGiveLevelZero) {
    const cg::Grid g = randomTexture(16, 16, 2111);
    const Pyramid p = mipPyramid(g);
    const LevelBlend b = mipLevels(p, Derivatives{});
    EXPECT_TRUE(b.fine == 0 && b.coarse == 0 && b.coarseWeight == 0)
        << "derivatives of 0 are a point: level 0 alone, got " << b.fine << ", " << b.coarse << ", "
        << b.coarseWeight << " (f below 1e-8 counts as 1e-8; §20.7)";
    const glm::vec2 uv(0.37f, 0.81f);
    EXPECT_NEAR(trilinear(p, uv, Derivatives{}, Border::Wrap), bilinear(g, uv, Border::Wrap), 1e-12)
        << "trilinear with no footprint is bilinear on level 0 (§20.7)";
}

// Guards against: a level past the coarsest (reading past the pyramid's end) when the footprint
// is wider than the whole texture.
TEST(Extremes, Task4_HugeDerivativesClampToTheCoarsest) {
    const cg::Grid g = randomTexture(16, 8, 2112);
    const Pyramid p = mipPyramid(g);
    double mean = 0;
    for (double v : g.values)
        mean += v / double(g.values.size());
    for (float d : {1.5f, 1e6f, 3e38f}) { // r > 1 even at the 2 x 1 and 1 x 1 levels
        const LevelBlend b = mipLevels(p, Derivatives{d, -d, d, d});
        EXPECT_TRUE(b.fine == int(p.size()) - 1 && b.coarse == b.fine && b.coarseWeight == 0)
            << "derivative " << d << ": the coarsest level alone, got " << b.fine << ", "
            << b.coarse << ", " << b.coarseWeight << " (§20.7)";
        EXPECT_NEAR(trilinear(p, {0.3f, 0.6f}, Derivatives{d, 0, 0, d}, Border::Clamp), mean, 1e-12)
            << "the 1 x 1 level is the texture's mean (§17.6)";
    }
}

// Guards against: level sizes taken as w / 2^m. A 12 x 10 pyramid is 12 x 10, 6 x 5, 3 x 2,
// 1 x 1: f = 0.3 spans r_1 = 0.3 min(6, 5) = 1.5 and r_2 = 0.3 min(3, 2) = 0.6, so levels 1 and
// 2 with weight 2 (0.6) - 1 = 0.2. (With 10 / 4 = 2.5 for level 2 the weight would be 0.5.)
TEST(Extremes, Task4_NonPowerOfTwoLevelsUseTheirOwnSize) {
    const Pyramid p = mipPyramid(cg::Grid(12, 10, 0.5));
    const LevelBlend b = mipLevels(p, Derivatives{0.3f, 0.3f, -0.3f, 0.3f});
    EXPECT_TRUE(b.fine == 1 && b.coarse == 2)
        << "levels 1 and 2, got " << b.fine << " and " << b.coarse << " (§20.7)";
    EXPECT_NEAR(b.coarseWeight, 0.2, 1e-6)
        << "r_2 = f min(w_2, h_2) with level 2's own size, 3 x 2, not 10 / 2^2 (§20.7, §17.6)";
}

// ---------------------------------------------------------------- Task 20.7

// Guards against: a cell index that overflows or goes negative far from the origin (int of a
// large double, & 255 of a negative). The noise repeats every 256 cells on each axis.
TEST(Extremes, Task7_FarFromTheOriginAndPeriodic) {
    for (glm::dvec3 p : {glm::dvec3(0.3, 0.6, 0.9), glm::dvec3(-5.25, 7.5, -0.125)})
        for (double shift : {256.0, -256.0 * 3, 256.0 * 4096})
            EXPECT_NEAR(perlinNoise(p + glm::dvec3(shift, 0, 0)), perlinNoise(p), 1e-9)
                << "noise repeats every 256 cells (the permutation is indexed mod 256): at x + "
                << shift << " (§20.8.2)";
}

// ---------------------------------------------------------------- bad arguments

TEST(BadInput, Task1_BadAxesAndCoordinates) {
    using cg::testing::expectRefused;
    expectRefused([] { texelSpan(0.5f, 0); }, "texels", "an axis of 0 texels");
    expectRefused([] { texelSpan(std::nanf(""), 4); }, "a NaN coordinate");
    expectRefused([] { texelSpan(INFINITY, 4); }, "an infinite coordinate");
    expectRefused([] { texelSpan(3e9f, 4); }, "a coordinate past 2^31");
    expectRefused(
        [] {
            nearest(cg::Grid(0, 0), {0.5f, 0.5f}, Border::Wrap);
        },
        "empty", "an empty texture");
}

TEST(BadInput, Task2_EmptyTexture) {
    cg::testing::expectRefused(
        [] {
            bilinear(cg::Grid(3, 0), {0.5f, 0.5f}, Border::Clamp);
        },
        "empty", "an empty texture");
}

TEST(BadInput, Task3_EmptyTexture) {
    cg::testing::expectRefused([] { mipPyramid(cg::Grid(0, 4)); }, "empty", "an empty texture");
}

TEST(BadInput, Task4_BadPyramidOrDerivatives) {
    using cg::testing::expectRefused;
    expectRefused([] { mipLevels({}, Derivatives{}); }, "empty", "an empty pyramid");
    const Pyramid p = {cg::Grid(2, 2, 0.5), cg::Grid(1, 1, 0.5)};
    expectRefused(
        [&] {
            mipLevels(p, Derivatives{std::nanf(""), 0, 0, 0});
        },
        "derivative", "a NaN derivative");
    expectRefused(
        [&] {
            mipLevels(p, Derivatives{0, 0, 0, -INFINITY});
        },
        "derivative", "an infinite derivative");
}

TEST(BadInput, Task5_CollinearTextureCoordinates) {
    using cg::testing::expectRefused;
    expectRefused(
        [] {
            tangentFrame({glm::dvec3(0), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0)},
                         {glm::dvec2(0), glm::dvec2(0.5, 0.5), glm::dvec2(1, 1)}, {0, 0, 1});
        },
        "collinear", "texture coordinates on one line: no parameterization");
    expectRefused(
        [] {
            tangentFrame({glm::dvec3(0), glm::dvec3(0, 0, 1), glm::dvec3(0, 1, 0)},
                         {glm::dvec2(0), glm::dvec2(1, 0), glm::dvec2(0, 1)}, {0, 0, 1});
        },
        "parallel", "dp/du along the normal");
}

TEST(BadInput, Task6_ZeroDirection) {
    using cg::testing::expectRefused;
    expectRefused([] { latLong({0, 0, 0}); }, "direction", "a zero direction");
    expectRefused([] { latLong({std::nan(""), 0, 1}); }, "direction", "a NaN direction");
}
