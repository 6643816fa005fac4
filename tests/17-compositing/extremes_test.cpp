// Lab 17-compositing at the edges (handouts/README.md: alpha 0 and 1, 8-bit premultiplied round
// trips; and unpremultiplying where alpha goes to 0, pyramids of sizes that are not powers of
// two, down to 1 x 1). Each test names the failure it guards against. Expected values are exact
// counts and closed forms, or OpenImageIO's.
#include "support.h"

#include <OpenImageIO/imageio.h>
#include <cstdint>

using namespace comp;
using namespace comptest;

// ---------------------------------------------------------------- Task 17.1

// Guards against: 0 / 0, a NaN in every pixel a layer leaves uncovered (there are many), and a
// rounding at alpha 1. Alpha 0: the pixel comes back as it is, colour and all (OpenImageIO's
// unpremult does the same); alpha 1: both directions are the identity, bit for bit.
TEST(Extremes, Task1_AlphaZeroAndOne) {
    const Rgba empty(0, 0, 0, 0), glow(0.25f, 0.5f, 1.0f, 0.0f), opaque(0.3f, 0.7f, 1.5f, 1.0f);
    const char* hint = "where alpha is 0 there is no colour to recover: return the pixel as it "
                       "is instead of dividing by alpha 0 (§17.4.3)";
    EXPECT_TRUE(same(unpremultiply(empty), empty))
        << "unpremultiply(0, 0, 0, 0) = " << show(unpremultiply(empty)) << ". " << hint;
    EXPECT_TRUE(same(unpremultiply(glow), glow))
        << "unpremultiply(0.25, 0.5, 1, 0) = " << show(unpremultiply(glow)) << ". " << hint;
    EXPECT_TRUE(same(premultiply(opaque), opaque)) << "at alpha 1 premultiplying changes nothing";
    EXPECT_TRUE(same(unpremultiply(opaque), opaque))
        << "at alpha 1 unpremultiplying changes nothing, got " << show(unpremultiply(opaque));
    EXPECT_TRUE(same(premultiply(Rgba(0.9f, 0.1f, 0.4f, 0.0f)), empty))
        << "a straight colour at alpha 0 premultiplies to (0, 0, 0, 0)";
}

// Guards against: multiplying by 1 / alpha, which is infinite for a float alpha below 2^-128
// (such alphas come from a stack of faint layers, or from a filter's far taps), so the colour
// becomes infinite. 2^-132 / 2^-130 = 1/4 and 2^-149 / 2^-149 = 1 are exact divisions.
TEST(Extremes, Task1_UnpremultiplyTinyAlpha) {
    const float a = std::ldexp(1.0f, -130), smallest = std::ldexp(1.0f, -149);
    const char* hint = "divide the colour by alpha: 1 / alpha overflows to infinity for alphas "
                       "below 2^-128, and colour x infinity is infinite (§17.4.3)";
    expectPixel(unpremultiply({a / 4, a / 2, a, a}), {0.25f, 0.5f, 1.0f, a}, 0.0, hint);
    expectPixel(unpremultiply({smallest, 0, smallest, smallest}), {1, 0, 1, smallest}, 0.0, hint);
}

// Guards against: believing that 8-bit premultiplied storage is lossless. A straight 8-bit
// channel c with 8-bit alpha A is premultiplied, stored in 8 bits (OpenImageIO's conversion to
// UINT8: round to nearest), unpremultiplied and stored again. The stored values round(c A /
// 255) are the A + 1 codes 0 .. A, and each comes back as exactly one c, so A + 1 of the 256
// values of c survive: 1 at A = 0, 2 at A = 1 (0 and 255), all 256 at A = 255. In all,
// 256 x 257 / 2 = 32896 of the 65536 pairs; each colour channel fares alone given A, so of the
// 2^32 RGBA values the sum over A of (A + 1)^3 = 32896^2 = 1 082 146 816 survive (25.2%).
TEST(Extremes, Task1_EightBitRoundTrip) {
    std::vector<float> values(256 * 256);
    for (int a = 0; a < 256; ++a)
        for (int c = 0; c < 256; ++c)
            values[size_t(a * 256 + c)] = premultiply(Rgba(c / 255.0f, 0, 0, a / 255.0f)).r;
    std::vector<uint8_t> stored(values.size());
    const auto toCodes = [&] {
        OIIO::convert_pixel_values(OIIO::TypeDesc::FLOAT, values.data(), OIIO::TypeDesc::UINT8,
                                   stored.data(), int(values.size()));
    };
    toCodes();
    for (int a = 0; a < 256; ++a)
        for (int c = 0; c < 256; ++c) {
            const size_t i = size_t(a * 256 + c);
            values[i] = unpremultiply(Rgba(stored[i] / 255.0f, 0, 0, a / 255.0f)).r;
        }
    toCodes();
    long pairs = 0;
    double rgba = 0;
    std::string wrong;
    for (int a = 0; a < 256; ++a) {
        long kept = 0;
        for (int c = 0; c < 256; ++c)
            kept += stored[size_t(a * 256 + c)] == c;
        if (kept != a + 1 && wrong.empty())
            wrong = "at alpha " + std::to_string(a) + "/255, " + std::to_string(kept) +
                    " colour values survive, not " + std::to_string(a + 1) + "; ";
        pairs += kept;
        rgba += double(kept) * kept * kept;
    }
    EXPECT_EQ(pairs, 32896) << wrong
                            << "premultiply c A and store; unpremultiply by A and store again "
                               "(an alpha of 0 returns the pixel as it is) (§17.4.3)";
    EXPECT_EQ(rgba, 1082146816.0) << "of the 2^32 RGBA8 values";
}

// ---------------------------------------------------------------- Task 17.2

// Guards against: adding 1/n^2 once per subsample, which for most n does not add up to 1 (n = 5
// gives 1.00000012, n = 7 gives 0.999999702), so that a shape meant to be opaque lets a little
// of the background through, or covers more than all of its pixel.
TEST(Extremes, Task2_FullCoverageIsExactlyOne) {
    const Region big = disc({8, 8}, 100);
    for (int n = 1; n <= 16; ++n) {
        EXPECT_EQ(coverage(big, 8, 8, n), 1.0f)
            << "n = " << n << ": count the subsamples inside and divide once by n^2 (§17.4.1)";
        EXPECT_EQ(paintLayer(big, {1, 1, 1}, 1, 2, 2, n).data[3], 1.0f)
            << "n = " << n << ": an opaque shape over a whole pixel has alpha exactly 1";
    }
}

// ---------------------------------------------------------------- Task 17.3

// Guards against: a formula that rounds where nothing is mixed, so that an opaque layer lets
// a trace of what is behind through, or a pixel that covers nothing changes what is behind it
// (forms like b + a.alpha (a / a.alpha - b), or a lerp). Bit for bit: an opaque a gives a, an
// empty a gives b, even over light far brighter than white.
TEST(Extremes, Task3_OpaqueAndEmptyLayersAreExact) {
    cg::Rng rng(1771, 2);
    for (int i = 0; i < 1000; ++i) {
        const float ab = rng.uniform();
        const Rgba a(rng.uniform(), rng.uniform(), rng.uniform(), 1.0f);
        const Rgba b(100 * rng.uniform() * ab, rng.uniform() * ab, rng.uniform() * ab, ab);
        ASSERT_TRUE(same(over(a, b), a))
            << "opaque a over b: " << show(over(a, b)) << ", want a = " << show(a)
            << ": a + (1 - 1) b is a exactly (§17.4.3)";
        ASSERT_TRUE(same(over(Rgba(0.0f), b), b))
            << "(0, 0, 0, 0) over b: " << show(over(Rgba(0.0f), b)) << ", want b = " << show(b);
    }
}

// Guards against: alpha that creeps past 1 or colour past what the layers hold, over many
// layers. 1000 layers of (0.8, 0.4, 0.2) at alpha 0.01 over nothing: alpha 1 - 0.99^1000 =
// 0.9999568 and colour 0.8, 0.4, 0.2 times that; float rounding over the stack stays below
// 1e-5 (measured: 2.3e-6).
TEST(Extremes, Task3_ThousandFaintLayers) {
    const Rgba layer(0.008f, 0.004f, 0.002f, 0.01f);
    Rgba acc(0.0f);
    for (int k = 0; k < 1000; ++k) {
        acc = over(layer, acc);
        ASSERT_LE(acc.a, 1.0f) << "after " << k + 1 << " layers alpha is " << acc.a;
    }
    const double alpha = 1 - std::pow(0.99, 1000);
    expectPixel(acc, Rgba(glm::dvec4(0.8 * alpha, 0.4 * alpha, 0.2 * alpha, alpha)), 1e-5,
                "1000 layers at alpha 0.01: alpha 1 - 0.99^1000 (§17.4.2)");
}

// ---------------------------------------------------------------- Task 17.4

// Guards against: factors that round where alpha is exactly 0 or 1, leaving a trace that
// should be nothing (an opaque b leaves nothing of a out of it; two opaque layers leave nothing
// for xor). Bit for bit, for opaque a and b, and for an empty b.
TEST(Extremes, Task4_OpaqueAndEmptyOperands) {
    const Rgba a(0.9f, 0.3f, 0.05f, 1.0f), b(0.1f, 0.2f, 0.7f, 1.0f), none(0.0f);
    const Rgba both[6] = {a, a, none, a, none, {a.r + b.r, a.g + b.g, a.b + b.b, 1.0f}};
    const Rgba emptyB[6] = {a, none, a, none, a, a};
    for (int k = 0; k < 6; ++k) {
        EXPECT_TRUE(same(composite(kOps[k], a, b), both[k]))
            << "opaque a " << name(kOps[k]) << " opaque b: " << show(composite(kOps[k], a, b))
            << ", want " << show(both[k]) << " exactly (§17.4.4)";
        EXPECT_TRUE(same(composite(kOps[k], a, none), emptyB[k]))
            << "opaque a " << name(kOps[k])
            << " (0, 0, 0, 0): " << show(composite(kOps[k], a, none)) << ", want "
            << show(emptyB[k]) << " exactly (§17.4.4)";
    }
}

// Guards against: clamping the light of plus to 1 (light adds, and a bright layer plus another
// is brighter still), or leaving its alpha above 1 (a pixel cannot be covered more than once
// over). (3, 2, 1, 0.7) plus (1, 1, 1, 0.6) = (4, 3, 2, 1).
TEST(Extremes, Task4_PlusClampsAlphaNotLight) {
    expectPixel(composite(Op::Plus, {3, 2, 1, 0.7f}, {1, 1, 1, 0.6f}), {4, 3, 2, 1}, 0.0,
                "plus adds the light, unclamped, and clamps only alpha to 1 (§17.4.4)");
}

// ---------------------------------------------------------------- Task 17.5

// Guards against: 0 / 0 where neither image covers the pixel, a NaN that a PNG cannot even
// store. Transparent over transparent is (0, 0, 0, 0) both ways, whatever colours the two
// images keep where they cover nothing.
TEST(Extremes, Task5_NothingOverNothing) {
    cg::Image a(3, 2, 4), b(3, 2, 4);
    for (size_t i = 0; i < a.data.size(); ++i) {
        a.data[i] = (i % 4 == 3) ? 0.0f : 0.1f * float(i % 7);
        b.data[i] = (i % 4 == 3) ? 0.0f : 0.9f - 0.1f * float(i % 5);
    }
    const char* hint = "nothing over nothing covers nothing: after over, alpha is 0, and "
                       "unpremultiply must return that pixel as it is (§17.4.3, §17.4.5)";
    expectClose(overInLinearLight(a, b), cg::Image(3, 2, 4, 0.0f), 0.0, hint);
    expectClose(overOnEncodedValues(a, b), cg::Image(3, 2, 4, 0.0f), 0.0, hint);
}

// ---------------------------------------------------------------- Task 17.6

// Guards against: a pyramid that stops before 1 x 1 (at the first side that reaches 1), halves
// a side of 1 to 0 (an empty level), or loses the last row or column of an odd size. Sizes that
// are not powers of two, thin and square, down to 1 x 1: floor(log2(max(w, h))) + 1 levels, and
// the top pixel is the mean of the base as OpenImageIO's computePixelStats has it.
TEST(Extremes, Task6_AnySizeDownToOnePixel) {
    const std::pair<int, int> sizes[] = {{1, 1}, {1, 7}, {7, 1}, {3, 5}, {1000, 3}, {129, 65}};
    for (auto [w, h] : sizes) {
        const cg::Image base = randomLayer(w, h, 1781 + uint64_t(w) * 7 + uint64_t(h));
        const std::vector<cg::Image> levels = mipPyramid(base);
        const size_t want = size_t(std::floor(std::log2(double(std::max(w, h))))) + 1;
        ASSERT_EQ(levels.size(), want) << w << "x" << h << ": levels down to and including 1 x 1";
        for (size_t k = 1; k < levels.size(); ++k) {
            ASSERT_EQ(levels[k].width, std::max(1, levels[k - 1].width / 2)) << w << "x" << h;
            ASSERT_EQ(levels[k].height, std::max(1, levels[k - 1].height / 2)) << w << "x" << h;
        }
        expectPixel(pixelAt(levels.back(), 0, 0), referenceMean(base), 2e-6,
                    std::to_string(w) + "x" + std::to_string(h) +
                        ": the 1 x 1 level is the mean of the whole base; an odd size's third "
                        "row or column counts in part, not never (§17.6)");
    }
}

// Guards against: weights that do not add up to 1 (a 2 x 2 mean's 1/4 used for the three taps
// of an odd size), which brighten or darken every level. A constant image of odd size stays
// that constant at every level, to rounding.
TEST(Extremes, Task6_ConstantStaysConstant) {
    const Rgba c(0.3f, 0.6f, 0.9f, 0.75f);
    const cg::Image base = mapPixels(cg::Image(27, 11, 4), [&](Rgba) { return c; });
    for (const cg::Image& level : mipPyramid(base))
        for (int y = 0; y < level.height; ++y)
            for (int x = 0; x < level.width; ++x)
                ASSERT_LE(largest(pixelAt(level, x, y) - c), 3e-7)
                    << level.width << "x" << level.height << " level, pixel (" << x << ", " << y
                    << "): " << show(pixelAt(level, x, y))
                    << "; the weights of each output pixel must add up to 1 (§17.6)";
}
