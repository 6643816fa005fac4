// Lab 20-texturing: Unit tests (worked values; the lookups against OpenImageIO's TextureSystem on
// a texture made by make_texture; the pyramid against make_texture's levels; Perlin noise against
// the values his reference code gives and its defining properties) and Images (the pictures
// against the references made by the solution). Extremes and bad input are in
// extremes_test.cpp. Test names carry the task id (Task4_ = Task 20.4).
#include "support.h"

#include "pictures.h"

#include <numbers>

using namespace texturingtest;

namespace {

// The tolerance against OpenImageIO. It forms x = u w - 1/2 in float: for |u| <= 3 on 16 to 64
// texels, x up to about 200 carries an error up to 2^-17 in its fraction, and the values (in
// [0, 1]) differ by up to 2.4e-6 (measured over these tests; 0 for nearest away from texel
// edges). 1e-5 is 4 times that, and a thousand times below the smallest mistake these tests
// catch (a swapped weight, a level off by one: 1e-2 and more).
constexpr double kOiioTolerance = 1e-5;

const char* modeName(Border b) {
    return cg::borderName(b);
}

} // namespace

// ---------------------------------------------------------------- Task 20.1

// x = u n - 1/2: u = 0.5 on 4 texels is x = 1.5 (between centres 1 and 2, half way); u = 0 is
// x = -0.5 (half way from the centre of texel -1, outside, to that of texel 0).
TEST(Unit, Task1_SpansWorked) {
    const char* hint = "x = u n - 1/2: texel i's centre is at u = (i + 1/2) / n (§9.6.2, §20.1)";
    TexelSpan s = texelSpan(0.5f, 4);
    EXPECT_EQ(s.first, 1) << hint;
    EXPECT_NEAR(s.frac, 0.5, 1e-12) << hint;
    s = texelSpan(0.625f, 4); // x = 2
    EXPECT_EQ(s.first, 2) << hint;
    EXPECT_NEAR(s.frac, 0.0, 1e-12) << hint;
    s = texelSpan(0.0f, 4);
    EXPECT_EQ(s.first, -1) << "u = 0 on 4 texels is x = -0.5, whose floor is -1; " << hint;
    EXPECT_NEAR(s.frac, 0.5, 1e-12) << hint;
}

// Negative coordinates: x = -3.2 has floor -4 and fraction 0.8. int(x) truncates toward zero
// (-3, fraction -0.2): the wrap then reads the wrong texel on the negative side.
TEST(Unit, Task1_SpansOfNegativeCoordinates) {
    const TexelSpan s = texelSpan(-0.27f, 10); // x = -2.7 - 0.5 = -3.2
    EXPECT_EQ(s.first, -4) << (s.first == -3 ? "that is x truncated toward zero: take the floor, "
                                               "-4 for x = -3.2 (§9.6.2)"
                                             : "the floor of x = u n - 1/2 (§9.6.2)");
    EXPECT_NEAR(s.frac, 0.8, 1e-6) << "the fraction is x - floor(x), in [0, 1) (§9.6.2)";
}

// Ten texels 0, 1, ..., 9 (their index as value): u = -0.05 is texel floor(-0.5) = -1, which
// wraps to 9, clamps to 0, mirrors to 0, and is black for Zero.
TEST(Unit, Task1_NearestOutsideByEachMode) {
    cg::Grid g(10, 1);
    for (int i = 0; i < 10; ++i)
        g.at(i, 0) = i;
    const double wrapped = nearest(g, {-0.05f, 0.5f}, Border::Wrap);
    EXPECT_EQ(wrapped, 9.0) << (wrapped == 0.0 ? "wrap by truncation: int(u w) is 0 for u = "
                                                 "-0.05, not -1; take the floor before wrapping "
                                                 "(§9.6.2, §20.1)"
                                               : "wrap: texel -1 is texel 9 (§20.1)");
    EXPECT_EQ(nearest(g, {-0.05f, 0.5f}, Border::Clamp), 0.0) << "clamp: the edge texel";
    EXPECT_EQ(nearest(g, {-0.05f, 0.5f}, Border::Zero), 0.0) << "zero: black outside";
    EXPECT_EQ(nearest(g, {1.05f, 0.5f}, Border::Mirror), 9.0) << "mirror: texel 10 is texel 9";
    EXPECT_EQ(nearest(g, {0.55f, 0.5f}, Border::Clamp), 5.0) << "inside: floor(u w) = 5";
}

// Nearest against TextureSystem (MipModeNoMIP, InterpClosest), every border mode, coordinates
// in [-2, 3) away from texel edges, a 16 x 16 and a 12 x 10 texture.
TEST(Unit, Task1_NearestMatchesOpenImageIO) {
    for (auto [w, h] : {std::pair{16, 16}, std::pair{12, 10}}) {
        const cg::Grid g = randomTexture(w, h, 2001 + w);
        const OiioTexture t = makeOiioTexture(g, "nearest" + std::to_string(w));
        cg::Rng rng(2002, 20);
        for (Border b : cg::kBorders) {
            double worst = 0;
            for (int k = 0; k < 400; ++k) {
                const glm::vec2 uv(awayFromEdges(rng, -2, 3, w), awayFromEdges(rng, -2, 3, h));
                const double got = nearest(g, uv, b);
                const double want = oiioLookup(t, OiioMode::Closest, uv, Derivatives{}, b);
                worst = std::max(worst, std::fabs(got - want));
                ASSERT_NEAR(got, want, kOiioTolerance)
                    << w << " x " << h << ", " << modeName(b) << ", (u, v) = (" << uv.x << ", "
                    << uv.y << "): the texel floor(u w), floor(v h), through the border mode "
                    << "(§9.6.2, §20.1)";
            }
            std::printf("  nearest, %d x %d, %s: largest difference from OpenImageIO %.2g\n", w, h,
                        modeName(b), worst);
        }
    }
}

// ---------------------------------------------------------------- Task 20.2

// At a texel centre, bilinear is that texel.
TEST(Unit, Task2_TexelCentresGiveTheirValues) {
    const cg::Grid g = randomTexture(5, 3, 2011);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 5; ++x)
            ASSERT_NEAR(bilinear(g, {(x + 0.5f) / 5, (y + 0.5f) / 3}, Border::Clamp), g.at(x, y),
                        1e-7)
                << "texel (" << x << ", " << y << ")'s centre ((i + 1/2) / w, (j + 1/2) / h) must "
                << "give that texel: x = u w - 1/2 (§20.7)";
}

// A 2 x 2 texture a b / c d at x = 0.25, y = 0.75 (u = 3/8, v = 5/8, clamped): weights
// (1 - 0.25, 0.25) across and (0.25, 0.75) down: 0.25 (0.75 a + 0.25 b) + 0.75 (0.75 c + 0.25 d).
TEST(Unit, Task2_WeightsWorked) {
    cg::Grid g(2, 2);
    g.at(0, 0) = 1, g.at(1, 0) = 2, g.at(0, 1) = 4, g.at(1, 1) = 8; // a b c d
    const double want = 0.25 * (0.75 * 1 + 0.25 * 2) + 0.75 * (0.75 * 4 + 0.25 * 8);
    const double swapped = 0.75 * (0.25 * 1 + 0.75 * 2) + 0.25 * (0.25 * 4 + 0.75 * 8);
    const double got = bilinear(g, {0.375f, 0.625f}, Border::Clamp);
    EXPECT_NEAR(got, want, 1e-9)
        << (std::fabs(got - swapped) < 1e-9
                ? "the bilinear weights are swapped: the texel at first gets 1 - frac, the one at "
                  "first + 1 gets frac (§20.7)"
                : "bilinear: (1 - frac) for texel first, frac for first + 1, on each axis (§20.7)");
}

// Bilinear against TextureSystem (MipModeNoMIP, InterpBilinear): every border mode, coordinates
// in [-2, 3), a power-of-two and a non-power-of-two texture.
TEST(Unit, Task2_BilinearMatchesOpenImageIO) {
    for (auto [w, h] : {std::pair{16, 16}, std::pair{12, 10}}) {
        const cg::Grid g = randomTexture(w, h, 2021 + w);
        const OiioTexture t = makeOiioTexture(g, "bilinear" + std::to_string(w));
        cg::Rng rng(2022, 20);
        for (Border b : cg::kBorders) {
            double worst = 0;
            for (int k = 0; k < 400; ++k) {
                const glm::vec2 uv(float(-2 + 5 * rng.uniformDouble()),
                                   float(-2 + 5 * rng.uniformDouble()));
                const double got = bilinear(g, uv, b);
                const double want = oiioLookup(t, OiioMode::Bilinear, uv, Derivatives{}, b);
                worst = std::max(worst, std::fabs(got - want));
                ASSERT_NEAR(got, want, kOiioTolerance)
                    << w << " x " << h << ", " << modeName(b) << ", (u, v) = (" << uv.x << ", "
                    << uv.y << "): the four texels around x = u w - 1/2, y = v h - 1/2, through "
                    << "the border mode, weighted by the fractions (§20.7)";
            }
            std::printf("  bilinear, %d x %d, %s: largest difference from OpenImageIO %.2g\n", w, h,
                        modeName(b), worst);
        }
    }
}

// ---------------------------------------------------------------- Task 20.3

// A power-of-two texture's pyramid is make_texture's with the box filter: each texel the mean of
// a 2 x 2 block, 32 x 16 -> 16 x 8 -> ... -> 1 x 1.
TEST(Unit, Task3_PowerOfTwoMatchesOpenImageIO) {
    const cg::Grid g = randomTexture(32, 16, 2031);
    const OiioTexture t = makeOiioTexture(g, "pyramid32");
    const Pyramid got = mipPyramid(g);
    ASSERT_EQ(got.size(), t.levels.size())
        << "32 x 16 halves to 16 x 8, 8 x 4, 4 x 2, 2 x 1, 1 x 1: 6 levels with level 0; an axis "
           "of 1 stays 1 while the other halves (§17.6)";
    for (size_t m = 0; m < got.size(); ++m) {
        ASSERT_EQ(got[m].width, t.levels[m].width) << "level " << m << "'s width (§17.6)";
        ASSERT_EQ(got[m].height, t.levels[m].height) << "level " << m << "'s height (§17.6)";
        EXPECT_LE(largestDifference(got[m], t.levels[m]), kOiioTolerance)
            << "level " << m << ": each texel the mean of the 2 x 2 block under it (§17.6)";
    }
}

// Odd sizes by the definition: 5 texels a b c d e become 2, each covering 2.5 of them:
// (a + b + c/2) / 2.5 and (c/2 + d + e) / 2.5; 3 x 1 becomes 1 x 1, the mean.
TEST(Unit, Task3_OddSizesWorked) {
    cg::Grid g(5, 1);
    for (int i = 0; i < 5; ++i)
        g.at(i, 0) = 1 << i; // 1 2 4 8 16
    const Pyramid p = mipPyramid(g);
    ASSERT_GE(p.size(), 2u);
    ASSERT_EQ(p[1].width, 2) << "5 texels halve to floor(5 / 2) = 2 (§17.6)";
    EXPECT_NEAR(p[1].at(0, 0), (1 + 2 + 2) / 2.5, 1e-12)
        << "each of the 2 new texels covers 2.5 old ones: the middle one is split, half to each "
           "(a box filter over the area each covers, §17.6)";
    EXPECT_NEAR(p[1].at(1, 0), (2 + 8 + 16) / 2.5, 1e-12) << "(c/2 + d + e) / 2.5 (§17.6)";
    cg::Grid three(3, 1);
    three.values = {3, 6, 12};
    const Pyramid q = mipPyramid(three);
    ASSERT_EQ(q.size(), 2u) << "3 x 1 becomes 1 x 1 and stops (§17.6)";
    EXPECT_NEAR(q[1].at(0, 0), 7.0, 1e-12) << "the mean of all three (§17.6)";
}

// A non-power-of-two texture: the sizes are make_texture's (12 x 10, 6 x 5, 3 x 2, 1 x 1), and
// the box filter keeps the mean of the texture at every level (each level's texels cover the
// texture exactly once).
TEST(Unit, Task3_NonPowerOfTwoSizesAndMean) {
    const cg::Grid g = randomTexture(12, 10, 2032);
    const OiioTexture t = makeOiioTexture(g, "pyramid12");
    const Pyramid p = mipPyramid(g);
    ASSERT_EQ(p.size(), t.levels.size()) << "floor(w / 2) x floor(h / 2) to 1 x 1 (§17.6)";
    double mean0 = 0;
    for (double v : g.values)
        mean0 += v / double(g.values.size());
    for (size_t m = 0; m < p.size(); ++m) {
        ASSERT_EQ(p[m].width, t.levels[m].width) << "level " << m << " (§17.6)";
        ASSERT_EQ(p[m].height, t.levels[m].height) << "level " << m << " (§17.6)";
        double mean = 0;
        for (double v : p[m].values)
            mean += v / double(p[m].values.size());
        EXPECT_NEAR(mean, mean0, 1e-12)
            << "level " << m << "'s mean: an area-weighted box keeps it exactly; a plain 2 x 2 "
            << "mean that drops the odd row or column does not (§17.6)";
    }
}

// ---------------------------------------------------------------- Task 20.4

// A 16 x 16 pyramid (16, 8, 4, 2, 1), every derivative of size f (so that which one is taken
// does not matter here; the next test asks that): f = 1.5 / 16 is r_0 = 1.5, r_1 = 0.75: levels 0
// and 1, weight 2 (0.75) - 1 = 0.5; f = 1 / 16 fits level 0 (magnification); f = 2 / 16 is r_1 = 1
// exactly: level 1 entire; f = 3 / 16 is r_2 = 0.75: levels 1 and 2, 0.5.
TEST(Unit, Task4_LevelsWorked) {
    const Pyramid p = mipPyramid(cg::Grid(16, 16, 0.5));
    const auto check = [&](float f, int fine, int coarse, double weight) {
        const LevelBlend b = mipLevels(p, Derivatives{f, -f, f, f}); // all four of size f
        const bool offByOne = b.fine == fine + 1 || b.coarse == coarse + 1 || b.fine == fine - 1 ||
                              b.coarse == coarse - 1;
        EXPECT_TRUE(b.fine == fine && b.coarse == coarse)
            << "footprint " << f * 16 << " texels at level 0: levels " << fine << " and " << coarse
            << ", got " << b.fine << " and " << b.coarse
            << (offByOne ? ": the MIP level is off by one: the coarse level is the finest m whose "
                           "texels hold the footprint, r_m = f min(w_m, h_m) <= 1 (§20.7, §17.6)"
                         : " (§20.7, §17.6)");
        EXPECT_NEAR(b.coarseWeight, weight, 1e-6)
            << "footprint " << f * 16 << " texels: the weight 2 r_m - 1 (§20.7)";
    };
    check(1.5f / 16, 0, 1, 0.5);
    check(1.0f / 16, 0, 0, 0.0);
    check(2.0f / 16, 0, 1, 1.0);
    check(3.0f / 16, 1, 2, 0.5);
}

// The filter width is the largest of the four derivatives: dudx = 1/16 and dvdy = 4/16 is a
// footprint of 4 texels (level 2 entire), not 1 (level 0: the long side aliased).
TEST(Unit, Task4_TheLargerDerivativeChoosesTheLevel) {
    const Pyramid p = mipPyramid(cg::Grid(16, 16, 0.5));
    const LevelBlend b = mipLevels(p, Derivatives{1.0f / 16, 0, 0, 4.0f / 16});
    EXPECT_EQ(b.coarse, 2)
        << (b.coarse == 0 ? "the level came from the smaller derivative: the footprint is the "
                            "larger one, or the texture aliases along the footprint's long side "
                            "(§20.7)"
                          : "the footprint is the largest of |dudx|, |dudy|, |dvdx|, |dvdy| "
                            "(§20.7)");
    EXPECT_NEAR(b.coarseWeight, 1.0, 1e-6) << "r_2 = 1 exactly: level 2 entire (§20.7)";
}

// Trilinear against TextureSystem (MipModeTrilinear, InterpBilinear) on OpenImageIO's own levels
// (so only the lookup is compared), derivatives from 1e-4 to 2 of the texture, each of the four
// random in sign and size, every border mode, a 64 x 64 and a 48 x 40 texture.
TEST(Unit, Task4_TrilinearMatchesOpenImageIO) {
    for (auto [w, h] : {std::pair{64, 64}, std::pair{48, 40}}) {
        const cg::Grid g = randomTexture(w, h, 2041 + w);
        const OiioTexture t = makeOiioTexture(g, "trilinear" + std::to_string(w));
        cg::Rng rng(2042, 20);
        const auto derivative = [&] {
            const double d = std::pow(10.0, -4 + 4.3 * rng.uniformDouble());
            return float(rng.uniformDouble() < 0.5 ? -d : d);
        };
        for (Border b : cg::kBorders) {
            double worst = 0;
            for (int k = 0; k < 300; ++k) {
                const glm::vec2 uv(float(-1 + 3 * rng.uniformDouble()),
                                   float(-1 + 3 * rng.uniformDouble()));
                const Derivatives d{derivative(), derivative(), derivative(), derivative()};
                const double got = trilinear(t.levels, uv, d, b);
                const double want = oiioLookup(t, OiioMode::Trilinear, uv, d, b);
                worst = std::max(worst, std::fabs(got - want));
                ASSERT_NEAR(got, want, kOiioTolerance)
                    << w << " x " << h << ", " << modeName(b) << ", (u, v) = (" << uv.x << ", "
                    << uv.y << "), derivatives (" << d.dudx << ", " << d.dvdx << ", " << d.dudy
                    << ", " << d.dvdy << "): check mipLevels first (Unit.Task4_LevelsWorked), then "
                    << "the blend (1 - w) fine + w coarse (§20.7, §17.6)";
            }
            std::printf("  trilinear, %d x %d, %s: largest difference from OpenImageIO %.2g\n", w,
                        h, modeName(b), worst);
        }
    }
}

// The point of MIP mapping: the shrunk zone plate (pictures.h) keeps far less alias through
// trilinear than through nearest or bilinear (cg::measureAliasing: nearest about 1).
TEST(Unit, Task4_TrilinearCutsTheAlias) {
    const Pyramid plate = mipPyramid(zonePlateTexture());
    const cg::ZonePlate seen{kPlateSize, 1.0};
    const double pointAlias =
        cg::measureAliasing(shrunkPlate(plate, Filter::Nearest), seen).aliased;
    const cg::AliasingMeasure tri =
        cg::measureAliasing(shrunkPlate(plate, Filter::Trilinear), seen);
    EXPECT_GT(pointAlias, 0.5)
        << "nearest without a MIP map should alias (about 1): check Task 20.1";
    EXPECT_LT(tri.aliased, 0.1 * pointAlias)
        << "trilinear left " << tri.aliased << " of the alias (nearest " << pointAlias
        << "): the level should come from the footprint, 4 texels a pixel here (§20.7)";
    EXPECT_GT(tri.passband, 0.5) << "trilinear blurred away the passband: a level too coarse "
                                    "(§20.7)";
}

// ---------------------------------------------------------------- Task 20.5

// A right triangle with p = u (2, 0, 0) + v (0, 3, 0): T = dp/du along +x, B = dp/dv along +y.
TEST(Unit, Task5_FrameOfAFlatTriangle) {
    const TangentFrame f =
        tangentFrame({glm::dvec3(0), glm::dvec3(2, 0, 0), glm::dvec3(0, 3, 0)},
                     {glm::dvec2(0), glm::dvec2(1, 0), glm::dvec2(0, 1)}, {0, 0, 1});
    const char* hint = "solve p1 - p0 = du1 T + dv1 B, p2 - p0 = du2 T + dv2 B (§20.3)";
    EXPECT_NEAR(glm::distance(f.tangent, glm::dvec3(1, 0, 0)), 0, 1e-12) << hint;
    EXPECT_NEAR(glm::distance(f.bitangent, glm::dvec3(0, 1, 0)), 0, 1e-12) << hint;
    EXPECT_NEAR(glm::distance(f.normal, glm::dvec3(0, 0, 1)), 0, 1e-12) << "the normal given";
}

// A sheared parameterization and a vertex normal tilted off the face: the frame must still be
// orthonormal, the tangent in the plane of dp/du and the normal.
TEST(Unit, Task5_FrameIsOrthonormal) {
    const glm::dvec3 n = glm::normalize(glm::dvec3(0.3, -0.2, 1));
    const TangentFrame f =
        tangentFrame({glm::dvec3(1, 1, 0), glm::dvec3(3, 1.5, 0.2), glm::dvec3(0.5, 4, -0.1)},
                     {glm::dvec2(0.1, 0.2), glm::dvec2(0.9, 0.3), glm::dvec2(0.2, 0.8)}, n);
    const char* hint = "tangent frame not orthonormalized: remove the tangent's part along the "
                       "normal, normalize it, and take the bitangent as +-(normal x tangent) "
                       "(§20.3)";
    EXPECT_NEAR(glm::dot(f.tangent, f.normal), 0, 1e-12) << hint;
    EXPECT_NEAR(glm::dot(f.bitangent, f.normal), 0, 1e-12) << hint;
    EXPECT_NEAR(glm::dot(f.tangent, f.bitangent), 0, 1e-12) << hint;
    EXPECT_NEAR(glm::length(f.tangent), 1, 1e-12) << hint;
    EXPECT_NEAR(glm::length(f.bitangent), 1, 1e-12) << hint;
    // dp/du solved by hand: du = (0.8, 0.1), dv = (0.1, 0.6), det = 0.47;
    // T = ((2, 0.5, 0.2) 0.6 - (-0.5, 3, -0.1) 0.1) / 0.47 = (1.25, 0, 0.13) / 0.47.
    const glm::dvec3 T = glm::dvec3(1.25, 0, 0.13) / 0.47;
    const glm::dvec3 t = glm::normalize(T - n * glm::dot(n, T));
    EXPECT_NEAR(glm::distance(f.tangent, t), 0, 1e-9) << "T = dp/du less its normal part (§20.3)";
}

// u mirrored (the texture flipped left to right): T = -x, and B must still point up +y, the way
// v grows, though normal x T is -y.
TEST(Unit, Task5_MirroredParameterizationKeepsItsBitangent) {
    const TangentFrame f =
        tangentFrame({glm::dvec3(0), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0)},
                     {glm::dvec2(1, 0), glm::dvec2(0, 0), glm::dvec2(1, 1)}, {0, 0, 1});
    EXPECT_NEAR(glm::distance(f.tangent, glm::dvec3(-1, 0, 0)), 0, 1e-12) << "T = dp/du (§20.3)";
    EXPECT_NEAR(glm::distance(f.bitangent, glm::dvec3(0, 1, 0)), 0, 1e-12)
        << "the bitangent follows dp/dv: flip normal x T when it points against it (§20.3)";
}

// A slope of 1/2 along the tangent tilts (0, 0, 1) back to normalize(-1/2, 0, 1).
TEST(Unit, Task5_BumpTiltsAgainstTheSlope) {
    const TangentFrame f; // x, y, z
    const glm::dvec3 n = bumpedNormal(f, 0.5, 0.0);
    EXPECT_NEAR(glm::distance(n, glm::normalize(glm::dvec3(-0.5, 0, 1))), 0, 1e-12)
        << "normalize(normal - dhdu tangent - dhdv bitangent): a surface rising along +u faces "
           "back toward -u (§20.2.2)";
    EXPECT_NEAR(glm::distance(bumpedNormal(f, 0, 0), glm::dvec3(0, 0, 1)), 0, 1e-15)
        << "no slope, no change (§20.2.2)";
    EXPECT_NEAR(glm::distance(bumpedNormal(f, 0, -2), glm::normalize(glm::dvec3(0, 2, 1))), 0,
                1e-12)
        << "the v slope tilts along the bitangent (§20.2.2)";
}

// ---------------------------------------------------------------- Task 20.6

TEST(Unit, Task6_ReflectionWorked) {
    const glm::dvec3 r = reflectDirection(glm::normalize(glm::dvec3(1, -1, 0)), {0, 1, 0});
    EXPECT_NEAR(glm::distance(r, glm::normalize(glm::dvec3(1, 1, 0))), 0, 1e-12)
        << "incident - 2 (n . incident) n: down-right becomes up-right (§20.2.1)";
}

// -z is the map's middle (1/2, 1/2); +x a quarter turn toward it, u = 3/4; -x u = 1/4; up v = 0,
// down v = 1; 45 degrees up v = 1/4.
TEST(Unit, Task6_LatLongWorked) {
    const char* hint = "u = 1/2 + atan2(x, -z) / (2 pi), v = acos(y / |d|) / pi (§20.2.1)";
    const auto near = [&](glm::dvec3 d, double u, double v) {
        const glm::dvec2 got = latLong(d);
        EXPECT_NEAR(got.x, u, 1e-12)
            << "u of (" << d.x << ", " << d.y << ", " << d.z << "); " << hint;
        EXPECT_NEAR(got.y, v, 1e-12)
            << "v of (" << d.x << ", " << d.y << ", " << d.z << "); " << hint;
    };
    near({0, 0, -1}, 0.5, 0.5);
    near({2, 0, 0}, 0.75, 0.5);
    near({-1, 0, 0}, 0.25, 0.5);
    near({0, 3, -1e-9}, 0.5, 0.0);
    near({0, -1, -1e-9}, 0.5, 1.0);
    near({0, 1, -1}, 0.5, 0.25);
}

// ---------------------------------------------------------------- Task 20.7

// Ken Perlin's reference implementation of improved noise (Java, 2002) gives these two values,
// published with it and reproduced in many languages (Rosetta Code's "Perlin noise" task).
TEST(Unit, Task7_PublishedValues) {
    const char* hint = "Perlin's improved noise (§20.8.2): the hash P[P[P[X] + Y] + Z] with the "
                       "permutation indexed mod 256, gradients[hash & 15], the fade 6t^5 - 15t^4 "
                       "+ 10t^3, and lerp(t, a, b) = a + t (b - a)";
    EXPECT_NEAR(perlinNoise({3.14, 42, 7}), 0.13691995878400012, 1e-15) << hint;
    EXPECT_NEAR(perlinNoise({-4.2, 10, 6}), 0.14208000000000043, 1e-15)
        << "a negative coordinate: its cell is floor(-4.2) = -5, wrapped to 251 by & 255. " << hint;
}

// At a lattice point the offset from its own corner is 0 and every other corner's weight is 0.
TEST(Unit, Task7_ZeroAtLatticePoints) {
    for (int x = -3; x <= 3; ++x)
        for (int y : {-7, 0, 5})
            for (int z : {-1, 2, 300})
                ASSERT_NEAR(perlinNoise(glm::dvec3(x, y, z)), 0, 1e-15)
                    << "noise at the lattice point (" << x << ", " << y << ", " << z
                    << ") is 0: its gradient dotted with a zero offset (§20.8.2)";
}

// The fade curve makes the noise's first derivative continuous across cell faces: the slopes
// just left and right of x = 3 agree to O(h); with a linear fade they jump by O(1).
TEST(Unit, Task7_DerivativeContinuousAcrossCells) {
    const double h = 1e-6;
    double worst = 0;
    for (double y : {0.3, 1.7, 4.45})
        for (double z : {0.2, 2.9}) {
            const double at = perlinNoise({3, y, z});
            const double left = (at - perlinNoise({3 - h, y, z})) / h;
            const double right = (perlinNoise({3 + h, y, z}) - at) / h;
            worst = std::max(worst, std::fabs(left - right));
        }
    EXPECT_LT(worst, 1e-3)
        << "the slope jumps by " << worst << " across a cell face: the fade curve replaced by a "
        << "linear one? 6t^5 - 15t^4 + 10t^3 has zero slope at 0 and 1, so the cells join "
           "smoothly (§20.8.2)";
}

// Over many points the noise stays within [-1, 1] and is not flat.
TEST(Unit, Task7_RangeAndSpread) {
    cg::Rng rng(2071, 20);
    double lo = 0, hi = 0, sumSq = 0;
    const int n = 20000;
    for (int k = 0; k < n; ++k) {
        const glm::dvec3 p(40 * rng.uniformDouble() - 20, 40 * rng.uniformDouble() - 20,
                           40 * rng.uniformDouble() - 20);
        const double v = perlinNoise(p);
        lo = std::min(lo, v), hi = std::max(hi, v), sumSq += v * v;
    }
    EXPECT_GE(lo, -1.0) << "improved noise stays in [-1, 1] (§20.8.2)";
    EXPECT_LE(hi, 1.0) << "improved noise stays in [-1, 1] (§20.8.2)";
    EXPECT_GT(std::sqrt(sumSq / n), 0.1) << "the noise is nearly flat (§20.8.2)";
}

// ---------------------------------------------------------------- Images

TEST(Images, Task4_Plane) {
    cg::testing::expectMatchesReference(
        "plane", cg::toImage(planePanels()),
        "the checkerboard plane by nearest, bilinear, trilinear, and trilinear with a footprint 4 "
        "times too large: the first two shimmer into moire toward the horizon, the third fades "
        "smoothly to grey, the fourth blurs too soon (§20.7)");
}

TEST(Images, Task4_ZonePlate) {
    cg::testing::expectMatchesReference(
        "zoneplate", cg::toImage(zonePlatePanels()),
        "the 512-texel zone plate shrunk to 128 by nearest, bilinear and trilinear: rings "
        "repeating toward the corners in the first two (alias), flat grey there in the third "
        "(§20.7, §18.20)");
}

TEST(Images, Task7_Surfaces) {
    cg::testing::expectMatchesReference(
        "surfaces", cg::toImage(surfacePanels()),
        "the sphere coloured by noise, bump-mapped by noise, and mirroring the environment: a "
        "shifted or blocky noise is Task 20.7, flat lighting Task 20.5, a scrambled reflection "
        "Task 20.6 (§20.2-20.3, §20.8.2)");
}
