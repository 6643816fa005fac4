// Lab 17-compositing: Unit tests (worked values, and the student's functions against
// OpenImageIO's ImageBufAlgo on the same layers) and Images (the pictures against the
// references made by the solution). Extremes are in extremes_test.cpp. Test names carry the
// task id (Task3_ = Task 17.3). Every expected value is derived in a comment or computed by
// OpenImageIO; none comes from running the code under test.
#include "support.h"

using namespace comp;
using namespace comptest;

// ---------------------------------------------------------------- Task 17.1

// (1, 0.5, 0.25) at alpha 1/2 is (0.5, 0.25, 0.125, 0.5), exactly (halving is exact); (0.8,
// 0.6, 0.4) at alpha 1/4 is (0.2, 0.15, 0.1, 0.25), and back.
TEST(Unit, Task1_WorkedValues) {
    const char* hint = "premultiplying multiplies the colour by alpha and leaves alpha as it is; "
                       "unpremultiplying divides by it (§17.4.3)";
    EXPECT_TRUE(same(premultiply({1, 0.5f, 0.25f, 0.5f}), {0.5f, 0.25f, 0.125f, 0.5f}))
        << "premultiply(1, 0.5, 0.25, 0.5) = " << show(premultiply({1, 0.5f, 0.25f, 0.5f}))
        << ", want (0.5, 0.25, 0.125, 0.5). " << hint;
    expectPixel(premultiply({0.8f, 0.6f, 0.4f, 0.25f}), {0.2f, 0.15f, 0.1f, 0.25f}, 2e-7, hint);
    expectPixel(unpremultiply({0.2f, 0.15f, 0.1f, 0.25f}), {0.8f, 0.6f, 0.4f, 0.25f}, 2e-7, hint);
}

// c a / a comes back as c within two roundings of float, 2 x 2^-24 relative, 1.2e-7 for c < 1
// (measured: 6e-8); the tolerance, 2.5e-7, leaves room for another order of the operations.
TEST(Unit, Task1_UnpremultiplyUndoesPremultiply) {
    cg::Rng rng(1701, 1);
    for (int i = 0; i < 2000; ++i) {
        const Rgba s(rng.uniform(), rng.uniform(), rng.uniform(), 0.001f + 0.999f * rng.uniform());
        expectPixel(unpremultiply(premultiply(s)), s, 2.5e-7,
                    "unpremultiply(premultiply(s)) should be s (§17.4.3)");
        if (HasFailure()) break;
    }
}

// Both directions against ImageBufAlgo::premult and ::unpremult on a 37 x 23 layer with
// alphas 0, 1 and between (measured: identical to the last bit; the tolerance, 4e-7 or about
// 3 units in the last place of 1, admits another order of the same operations).
TEST(Unit, Task1_MatchesOpenImageIO) {
    const cg::Image layer = randomLayer(37, 23, 1702);
    const cg::Image straight = mapPixels(layer, unpremultiply);
    expectClose(straight, fromBuf(IBA::unpremult(toBuf(layer))), 4e-7,
                "unpremultiply, against OpenImageIO's unpremult: the colour over alpha, and a "
                "pixel of alpha 0 left as it is (§17.4.3)");
    expectClose(mapPixels(straight, premultiply), fromBuf(IBA::premult(toBuf(straight))), 4e-7,
                "premultiply, against OpenImageIO's premult (§17.4.3)");
}

// ---------------------------------------------------------------- Task 17.2

// A pixel well inside a disc is covered by every subsample, one far outside by none.
TEST(Unit, Task2_WholeAndEmptyPixels) {
    const Region d = disc({20, 20}, 10);
    for (int n = 1; n <= 6; ++n) {
        EXPECT_EQ(coverage(d, 19, 20, n), 1.0f) << "n = " << n << ": pixel (19, 20) lies inside";
        EXPECT_EQ(coverage(d, 2, 3, n), 0.0f) << "n = " << n << ": pixel (2, 3) lies outside";
    }
}

// The subsamples are the centres of an n x n grid in the pixel. The edge x = 10.5 halves
// pixel 10: n = 2 puts a centre at 10.25 in and one at 10.75 out, 1/2; n = 3 puts one at 10.5
// exactly, which is not inside (x < 10.5 is strict), 1/3. The edge x = 10.25 at n = 4 leaves
// only 10.125 inside, 1/4; at n = 2 none (10.25 is on the edge). The diagonal x + y < 21
// through pixel (10, 10) at n = 4: of the offsets a, b in {1, 3, 5, 7} / 8 those with a + b < 1
// are 6 of 16 (4 lie on the edge itself), 0.375. The edge y = 7.25 at n = 4: 1/4.
TEST(Unit, Task2_CountsTheSubsampleCentres) {
    const char* hint = "the subsamples of pixel (x, y) are (x + (i + 1/2) / n, y + (j + 1/2) / n): "
                       "the centres of an n x n grid of squares, not its corners (§17.4.1)";
    const Region half = halfPlane({10.5, 0}, {1, 0}), quarter = halfPlane({10.25, 0}, {1, 0});
    EXPECT_EQ(coverage(half, 10, 3, 2), 0.5f) << hint;
    EXPECT_EQ(coverage(half, 10, 3, 4), 0.5f) << hint;
    EXPECT_EQ(coverage(half, 10, 3, 3), 1.0f / 3.0f) << hint;
    EXPECT_EQ(coverage(quarter, 10, 0, 4), 0.25f) << hint;
    EXPECT_EQ(coverage(quarter, 10, 0, 2), 0.0f) << hint;
    EXPECT_EQ(coverage(halfPlane({10.5, 10.5}, {1, 1}), 10, 10, 4), 0.375f) << hint;
    EXPECT_EQ(coverage(halfPlane({0, 7.25}, {0, 1}), 2, 7, 4), 0.25f)
        << "y runs down the rows: subsample row j is at y + (j + 1/2) / n. " << hint;
}

// The coverages of a disc add up to its area. A disc of radius 20.5 has area pi 20.5^2 =
// 1320.25; 8 x 8 subsamples per pixel count it to within a fraction of a pixel (measured:
// 1319.88, an error of 0.38); the tolerance is 1 pixel.
TEST(Unit, Task2_CoveragesAddUpToTheArea) {
    const Region d = disc({31.7, 32.3}, 20.5);
    double sum = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            sum += coverage(d, x, y, 8);
    EXPECT_NEAR(sum, M_PI * 20.5 * 20.5, 1.0)
        << "the coverages of every pixel should add up to the disc's area: each is the number "
           "of subsamples inside over n^2 (§17.4.1)";
}

// A 16 x 4 layer of x < 10.5 in (0.8, 0.4, 0.2) through opacity 1/2: column 3 is covered,
// alpha 0.5, colour (0.4, 0.2, 0.1); column 10 half covered at n = 4, alpha 0.25, colour (0.2,
// 0.1, 0.05); column 12 uncovered, (0, 0, 0, 0).
TEST(Unit, Task2_LayerAlphaIsCoverageTimesOpacity) {
    const cg::Image layer =
        paintLayer(halfPlane({10.5, 0}, {1, 0}), {0.8f, 0.4f, 0.2f}, 0.5f, 16, 4, 4);
    ASSERT_EQ(layer.width, 16);
    ASSERT_EQ(layer.height, 4);
    ASSERT_EQ(layer.channels, 4) << "a layer is RGBA";
    const char* hint = "alpha = coverage x opacity, and the colour premultiplied by that alpha "
                       "(§17.4.1, §17.4.3)";
    expectPixel(pixelAt(layer, 3, 1), {0.4f, 0.2f, 0.1f, 0.5f}, 2e-7, hint);
    expectPixel(pixelAt(layer, 10, 2), {0.2f, 0.1f, 0.05f, 0.25f}, 2e-7, hint);
    EXPECT_TRUE(same(pixelAt(layer, 12, 0), Rgba(0.0f)))
        << "an uncovered pixel is (0, 0, 0, 0), got " << show(pixelAt(layer, 12, 0)) << ". "
        << hint;
}

// ---------------------------------------------------------------- Task 17.3

// (0.2, 0.1, 0, 0.5) over (0, 0, 0.8, 0.8) = a + 0.5 b = (0.2, 0.1, 0.4, 0.9) (OpenImageIO's
// over gives the same). (0.3, 0.3, 0.3, 0.6) over (0.5, 0.25, 0, 1) = a + 0.4 b = (0.5, 0.4, 0.3,
// 1). The message names the mistake the result matches.
TEST(Unit, Task3_WorkedValues) {
    const Rgba a(0.2f, 0.1f, 0.0f, 0.5f), b(0.0f, 0.0f, 0.8f, 0.8f);
    const Rgba got = over(a, b);
    std::string why = "a over b is a + (1 - a.alpha) b, every channel (§17.4.2-17.4.3)";
    if (largest(got - Rgba(0.04f, 0.02f, 0.8f, 0.9f)) < 1e-6)
        why = "that is b over a: the operands are swapped; a is in front (§17.4.2)";
    else if (largest(Rgba(got.r, got.g, got.b, 0) - Rgba(0.1f, 0.05f, 0.4f, 0)) < 1e-6)
        why = "that is a.alpha a + (1 - a.alpha) b, the formula for straight colours: these "
              "are premultiplied, a's colour is already multiplied by its alpha (§17.4.3)";
    expectPixel(got, {0.2f, 0.1f, 0.4f, 0.9f}, 3e-7, why);
    expectPixel(over({0.3f, 0.3f, 0.3f, 0.6f}, {0.5f, 0.25f, 0.0f, 1.0f}), {0.5f, 0.4f, 0.3f, 1.0f},
                3e-7, "a + (1 - a.alpha) b (§17.4.2-17.4.3)");
}

// Against ImageBufAlgo::over, on 41 x 29 layers with alphas 0, 1 and between (measured:
// identical to the last bit; tolerance 4e-7, as in Task1_MatchesOpenImageIO).
TEST(Unit, Task3_MatchesOpenImageIO) {
    const cg::Image a = randomLayer(41, 29, 1731), b = randomLayer(41, 29, 1732);
    expectClose(overImages(a, b), fromBuf(IBA::over(toBuf(a), toBuf(b))), 4e-7,
                "a over b against OpenImageIO's over: a + (1 - a.alpha) b for every channel of "
                "premultiplied pixels (§17.4.3)");
}

// Premultiplied over is associative, which is why a stack can be composited in any grouping
// (a renderer's layers front to back, a paint program's back to front). (a over b) over c and
// a over (b over c) agree to rounding (measured: 1.2e-7).
TEST(Unit, Task3_OverIsAssociative) {
    const cg::Image a = randomLayer(23, 19, 1733), b = randomLayer(23, 19, 1734),
                    c = randomLayer(23, 19, 1735);
    expectClose(overImages(overImages(a, b), c), overImages(a, overImages(b, c)), 5e-7,
                "(a over b) over c should be a over (b over c): true of the premultiplied "
                "formula, not of the straight one (§17.4.3)");
}

// Coverage is not transparency (§17.4.1). Column 10 is half covered by x < 10.5 and half by
// its complement: together they cover it, yet over gives alpha 1/2 + (1 - 1/2) 1/2 = 3/4, as it
// does for the same half twice (which covers only 1/2). Over cannot know which part of the
// pixel each layer covers: it treats the two coverages as independent.
TEST(Unit, Task3_HalfCoveredTwiceIsThreeQuarters) {
    const Region left = halfPlane({10.5, 0}, {1, 0});
    const cg::Image a = paintLayer(left, {1, 1, 1}, 1, 12, 1, 4);
    const cg::Image b = paintLayer(outside(left), {1, 1, 1}, 1, 12, 1, 4);
    const char* hint = "over of two layers that cover half the pixel each is 1/2 + (1 - 1/2) "
                       "1/2 = 3/4, whichever halves they cover (§17.4.1-17.4.2)";
    EXPECT_NEAR(pixelAt(overImages(a, b), 10, 0).a, 0.75f, 1e-7) << hint;
    EXPECT_NEAR(pixelAt(overImages(a, a), 10, 0).a, 0.75f, 1e-7) << hint;
}

// ---------------------------------------------------------------- Task 17.4

// a = red at alpha 0.6, (0.6, 0, 0, 0.6); b = half-bright blue at alpha 0.8, (0, 0, 0.4, 0.8).
//   over: a + 0.4 b = (0.6, 0, 0.16, 0.92)      in: 0.8 a = (0.48, 0, 0, 0.48)
//   out:  0.2 a = (0.12, 0, 0, 0.12)            atop: 0.8 a + 0.4 b = (0.48, 0, 0.16, 0.8)
//   xor:  0.2 a + 0.4 b = (0.12, 0, 0.16, 0.44) plus: (0.6, 0, 0.4, min(1, 1.4) = 1)
TEST(Unit, Task4_WorkedValues) {
    const Rgba a(0.6f, 0, 0, 0.6f), b(0, 0, 0.4f, 0.8f);
    const Rgba want[6] = {{0.6f, 0, 0.16f, 0.92f}, {0.48f, 0, 0, 0.48f},     {0.12f, 0, 0, 0.12f},
                          {0.48f, 0, 0.16f, 0.8f}, {0.12f, 0, 0.16f, 0.44f}, {0.6f, 0, 0.4f, 1}};
    for (int k = 0; k < 6; ++k)
        expectPixel(composite(kOps[k], a, b), want[k], 3e-7,
                    std::string("a ") + name(kOps[k]) +
                        " b: a Fa + b Fb with the factors of compositing.h's table, alpha "
                        "too (§17.4.4)");
}

// Each operator against OpenImageIO on 31 x 17 layers: over by ImageBufAlgo::over, the others
// by its mul, add and invert with Porter and Duff's factors, plus by add and clamp (measured:
// identical to the last bit; tolerance 4e-7).
TEST(Unit, Task4_MatchesOpenImageIO) {
    const cg::Image a = randomLayer(31, 17, 1741), b = randomLayer(31, 17, 1742);
    for (Op op : kOps)
        expectClose(compositeImages(op, a, b), referenceComposite(op, a, b), 4e-7,
                    std::string("a ") + name(op) +
                        " b against OpenImageIO: check that operator's two factors in the table "
                        "of compositing.h (§17.4.4)");
}

// The operators split one pixel into the regions a only, b only, and both (Porter and Duff):
// a in b + a out b = a; a atop b = a in b + b out a; a xor b = a out b + b out a;
// a over b = a + b out a. Within rounding (measured: 6e-8).
TEST(Unit, Task4_OperatorsSplitThePixel) {
    const Rgba a(0.3f, 0.5f, 0.1f, 0.7f), b(0.2f, 0.1f, 0.35f, 0.4f);
    const auto op = [](Op o, Rgba p, Rgba q) { return composite(o, p, q); };
    const char* hint = "in, out, atop, xor and over are sums of the same three parts of the "
                       "pixel: check the factors in the table of compositing.h (§17.4.4)";
    expectPixel(op(Op::In, a, b) + op(Op::Out, a, b), a, 3e-7, std::string("in + out: ") + hint);
    expectPixel(op(Op::Atop, a, b), op(Op::In, a, b) + op(Op::Out, b, a), 3e-7,
                std::string("atop: ") + hint);
    expectPixel(op(Op::Xor, a, b), op(Op::Out, a, b) + op(Op::Out, b, a), 3e-7,
                std::string("xor: ") + hint);
    expectPixel(op(Op::Over, a, b), a + op(Op::Out, b, a), 3e-7, std::string("over: ") + hint);
}

// ---------------------------------------------------------------- Task 17.5

// White at alpha 1/2 over opaque black. In linear light half the pixel gives white light and
// half none: linear 0.5, stored encoded as 1.055 0.5^(1/2.4) - 0.055 = 0.7354 (PNG code 188).
// On the encoded values the result is the encoded 0.5 (code 128), which decodes to 0.214:
// less than half the light. (OpenImageIO's sRGB curve gives 0.73535; tolerance 1e-5.)
TEST(Unit, Task5_HalfWhiteOverBlack) {
    cg::Image white(1, 1, 4, 1.0f), black(1, 1, 4, 0.0f);
    white.data[3] = 0.5f;
    black.data[3] = 1.0f;
    const cg::Image linear = overInLinearLight(white, black);
    const cg::Image encoded = overOnEncodedValues(white, black);
    ASSERT_EQ(linear.data.size(), 4u);
    ASSERT_EQ(encoded.data.size(), 4u);
    EXPECT_NEAR(linear.data[0], 0.73536, 1e-5)
        << (std::fabs(linear.data[0] - 0.5f) < 1e-4
                ? "0.5 is what compositing the encoded values gives: overInLinearLight must "
                  "decode the colour first (cg::decodeSrgb) and encode the result (§17.4.5)"
                : "half white over black is linear 0.5, stored as sRGB 0.7354 (§17.4.5)");
    EXPECT_NEAR(linear.data[3], 1.0f, 1e-7) << "over an opaque b the result is opaque";
    EXPECT_NEAR(encoded.data[0], 0.5f, 1e-6)
        << "on the encoded values: 0.5 x 1 + (1 - 0.5) x 0; overOnEncodedValues neither decodes "
           "nor encodes (§17.4.5)";
}

// Against OpenImageIO alone (colorconvert, premult, over, unpremult, colorconvert) on 29 x 19
// layers stored as PNGs store them (measured: identical to the last bit; tolerance 2e-6).
TEST(Unit, Task5_LinearLightMatchesOpenImageIO) {
    const cg::Image a = randomStoredLayer(29, 19, 1751), b = randomStoredLayer(29, 19, 1752);
    expectClose(overInLinearLight(a, b), referenceStoredOver(a, b, true), 2e-6,
                "against OpenImageIO's decode, premult, over, unpremult, encode (§17.4.5)");
}

TEST(Unit, Task5_EncodedValuesMatchOpenImageIO) {
    const cg::Image a = randomStoredLayer(29, 19, 1753), b = randomStoredLayer(29, 19, 1754);
    expectClose(overOnEncodedValues(a, b), referenceStoredOver(a, b, false), 2e-6,
                "against OpenImageIO's premult, over, unpremult on the encoded values, "
                "without colour conversion (§17.4.5)");
}

// Where a is opaque or absent the two ways agree: a opaque shows a, a absent shows b, and
// neither mixes two colours. The difference lives in the pixels that a covers in part
// (OpenImageIO's sRGB curve there and back costs up to 8.2e-6 here; tolerance 3e-5).
TEST(Unit, Task5_WaysAgreeWhereNothingMixes) {
    cg::Image a = randomStoredLayer(17, 13, 1755), b = randomStoredLayer(17, 13, 1756, true);
    for (size_t i = 3; i < a.data.size(); i += 4)
        a.data[i] = (i / 4) % 2 ? 1.0f : 0.0f;
    expectClose(overInLinearLight(a, b), overOnEncodedValues(a, b), 3e-5,
                "with alpha 0 or 1 in front, compositing in linear light and on encoded values "
                "give the same picture (§17.4.5)");
}

// ---------------------------------------------------------------- Task 17.6

// A 4 x 2 image with red x + 4y and green 10x: one level down, 2 x 1, is the mean of each 2 x 2
// block: red (0 + 1 + 4 + 5) / 4 = 2.5 and (2 + 3 + 6 + 7) / 4 = 4.5, green 5 and 25. Then a
// 64 x 48 layer against ImageBufAlgo::resize with a box of one destination pixel, which for
// halving is the 2 x 2 mean (measured: 6e-8; tolerance 4e-7).
TEST(Unit, Task6_EvenSizesAverageTwoByTwo) {
    cg::Image small(4, 2, 4);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x)
            setPixel(small, x, y, Rgba(x + 4 * y, 10 * x, y, 1));
    const cg::Image level = downsample(small);
    ASSERT_EQ(level.width, 2);
    ASSERT_EQ(level.height, 1);
    ASSERT_EQ(level.channels, 4);
    const char* hint = "pixel (x, y) of the next level is the mean of pixels 2x, 2x + 1 of rows "
                       "2y, 2y + 1 (§17.6)";
    expectPixel(pixelAt(level, 0, 0), {2.5f, 5, 0.5f, 1}, 1e-6, hint);
    expectPixel(pixelAt(level, 1, 0), {4.5f, 25, 0.5f, 1}, 1e-6, hint);
    const cg::Image big = randomLayer(64, 48, 1761);
    OIIO::ImageBuf half(OIIO::ImageSpec(32, 24, 4, OIIO::TypeDesc::FLOAT));
    ASSERT_TRUE(IBA::resize(half, toBuf(big), "box", 1.0f)) << half.geterror();
    expectClose(downsample(big), fromBuf(half), 4e-7,
                std::string("against OpenImageIO's resize with a box filter: ") + hint);
}

// An odd size n = 2m + 1 goes to m pixels, each covering n / m source pixels: for 5 -> 2, 2.5
// each, so pixel 0 takes 1, 1 and 1/2 of source pixels 0, 1, 2, weights (0.4, 0.4, 0.2), and
// pixel 1 (0.2, 0.4, 0.4) of 2, 3, 4. Source values 1, 2, 4, 8, 16 give 0.4 + 0.8 + 0.8 = 2 and
// 0.8 + 3.2 + 6.4 = 10.4. For 7 -> 3 the weights are (3, 3, 1) / 7, (2, 3, 2) / 7, (1, 3, 3) / 7
// on source pixels 0-2, 2-4, 4-6; with values 2^j: 13/7, 64/7, 304/7. 3 -> 1 is the mean.
TEST(Unit, Task6_OddSizesWeighByArea) {
    const auto row = [](std::vector<float> values, bool vertical) {
        cg::Image im(vertical ? 1 : int(values.size()), vertical ? int(values.size()) : 1, 4);
        for (size_t i = 0; i < values.size(); ++i)
            setPixel(im, vertical ? 0 : int(i), vertical ? int(i) : 0, Rgba(values[i], 0, 0, 1));
        return im;
    };
    for (bool vertical : {false, true}) {
        const cg::Image five = downsample(row({1, 2, 4, 8, 16}, vertical));
        ASSERT_EQ(five.data.size(), 8u) << "5 pixels go to 2";
        const float r0 = five.data[0], r1 = five.data[4];
        std::string why = "pixel i of an odd size 2m + 1 covers (2m + 1) / m source pixels: "
                          "weights by area, here (0.4, 0.4, 0.2) and (0.2, 0.4, 0.4) (§17.6)";
        if (std::fabs(r0 - 1.5f) < 1e-4 && std::fabs(r1 - 6.0f) < 1e-4)
            why = "that is the 2 x 2 box of an even size: an odd size's last column (or row) is "
                  "dropped, and the level loses its share of the picture (§17.6)";
        else if (std::fabs(r0 - 7.0f / 3) < 1e-4)
            why = "three source pixels with equal weights: the third lies only half inside; "
                  "weigh each pixel by the area of it that is covered (§17.6)";
        EXPECT_NEAR(r0, 2.0f, 1e-6) << (vertical ? "a column of 5: " : "a row of 5: ") << why;
        EXPECT_NEAR(r1, 10.4f, 4e-6) << (vertical ? "a column of 5: " : "a row of 5: ") << why;
        const cg::Image seven = downsample(row({1, 2, 4, 8, 16, 32, 64}, vertical));
        ASSERT_EQ(seven.data.size(), 12u) << "7 pixels go to 3";
        EXPECT_NEAR(seven.data[0], 13.0f / 7, 1e-6) << why;
        EXPECT_NEAR(seven.data[4], 64.0f / 7, 4e-6) << why;
        EXPECT_NEAR(seven.data[8], 304.0f / 7, 2e-5) << why;
        const cg::Image three = downsample(row({1, 2, 4}, vertical));
        ASSERT_EQ(three.data.size(), 4u) << "3 pixels go to 1";
        EXPECT_NEAR(three.data[0], 7.0f / 3, 1e-6) << why;
    }
}

// Sizes halve with integer division and stop at 1: 64 x 64 has 7 levels, 100 x 37 goes 50 x
// 18, 25 x 9, 12 x 4, 6 x 2, 3 x 1, 1 x 1 (7 levels), and 5 x 2 goes 2 x 1, 1 x 1.
TEST(Unit, Task6_PyramidSizes) {
    const auto sizes = [](int w, int h) {
        std::vector<std::pair<int, int>> s;
        for (const cg::Image& level : mipPyramid(cg::Image(w, h, 4, 0.5f)))
            s.push_back({level.width, level.height});
        return s;
    };
    using S = std::vector<std::pair<int, int>>;
    const char* hint = "each level is max(1, w / 2) x max(1, h / 2) of the one before, down to "
                       "and including 1 x 1 (§17.6)";
    EXPECT_EQ(sizes(64, 64), (S{{64, 64}, {32, 32}, {16, 16}, {8, 8}, {4, 4}, {2, 2}, {1, 1}}))
        << hint;
    EXPECT_EQ(sizes(100, 37), (S{{100, 37}, {50, 18}, {25, 9}, {12, 4}, {6, 2}, {3, 1}, {1, 1}}))
        << hint;
    EXPECT_EQ(sizes(5, 2), (S{{5, 2}, {2, 1}, {1, 1}})) << hint;
}

// A box filter that weighs by area keeps the mean: every level of a 37 x 23 layer has the mean
// of the base, as OpenImageIO's computePixelStats measures it (measured: within 6e-8;
// tolerance 1e-6).
TEST(Unit, Task6_EveryLevelKeepsTheMean) {
    const cg::Image base = randomLayer(37, 23, 1762);
    const Rgba want = referenceMean(base);
    const std::vector<cg::Image> levels = mipPyramid(base);
    ASSERT_EQ(levels.size(), 6u) << "37 x 23, 18 x 11, 9 x 5, 4 x 2, 2 x 1, 1 x 1";
    for (size_t k = 0; k < levels.size(); ++k)
        expectPixel(Rgba(mean(levels[k])), want, 1e-6,
                    "level " + std::to_string(k) + " (" + std::to_string(levels[k].width) + "x" +
                        std::to_string(levels[k].height) +
                        "): its mean should be the base's; a level that drops the last column "
                        "of an odd size, or weights that do not add up to 1, change it (§17.6)");
}

// ---------------------------------------------------------------- Images

TEST(Images, Task3_LayerStack) {
    cg::testing::expectMatchesReference(
        "layers", stackPicture(),
        "layers over a gradient: hard edges where the coverage should be partial are Task "
        "17.2's; dark fringes around the shapes, or filters that darken what is behind them "
        "too much, are over's (§17.4.2-17.4.3)");
}

TEST(Images, Task3_SeamAlongTheCut) {
    cg::testing::expectMatchesReference(
        "seam", seamPicture(),
        "left: the two halves of the disc show a light seam along the cut, right: none; over "
        "takes the halves' coverages as independent (§17.4.1)");
}

TEST(Images, Task4_Operators) {
    cg::testing::expectMatchesReference(
        "operators", operatorsPicture(),
        "over, in, out (top) and atop, xor, plus (bottom) of a disc a and a square b: a panel "
        "that differs names the operator whose factors to check (§17.4.4)");
}

TEST(Images, Task5_LinearVsEncoded) {
    cg::testing::expectMatchesReference(
        "linear_vs_encoded", linearVsEncodedPicture(),
        "top row in linear light, bottom row on encoded values: the bottom's edges are darker; "
        "if both rows look alike, one of the two functions decodes when it should not, or does "
        "not when it should (§17.4.5)");
}

TEST(Images, Task6_Pyramid) {
    cg::testing::expectMatchesReference(
        "mip", mipPicture(),
        "the pyramid of a 97 x 61 disc of rings, each level enlarged: a level shifted by a pixel "
        "or a ring of the wrong brightness is downsample's; check odd sizes (§17.6)");
}
