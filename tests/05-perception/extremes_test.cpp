// Lab 05-perception: the edges of the input domain (suite Extremes) and refused input (suite
// BadInput). Each test says the failure it guards against.
#include "support.h"

#include <limits>

using namespace perception;
using namespace ptest;
using cg::testing::expectRefused;

// ---------------------------------------------------------------- L* near black and white

// Guards against: L* without its straight segment near black, where the cube root alone gives
// negative lightness (116 * 0.1 - 16 = -4.4 at Y / Yn = 0.001).
TEST(Extremes, Task1_NearBlackUsesLinearSegment) {
    for (double y : {0.0, 1e-6, 1e-4, 0.001, 0.005, 0.0088})
        EXPECT_NEAR(lightness(y * 80, 80), std::pow(29.0 / 3, 3) * y, 1e-9)
            << "near black, L* = (29/3)^3 Y / Yn = 903.3 Y / Yn (at Y / Yn = " << y
            << "): use f's linear segment below (6/29)^3, not the cube root (reread §28.9)";
}

// Guards against: the two pieces of f meeting at the wrong place (0.008856 rounded to 0.008,
// or the threshold applied to L* instead of to Y / Yn), which leaves a jump in L*.
TEST(Extremes, Task1_PiecesMeetAtEight) {
    const double t = std::pow(6.0 / 29, 3); // where the segment and the cube root meet: L* 8
    for (double y : {t * (1 - 1e-9), t, t * (1 + 1e-9)})
        EXPECT_NEAR(lightness(y * 80, 80), 8, 1e-6)
            << "at Y / Yn = (6/29)^3 both pieces of f give L* 8 (reread §28.9)";
    EXPECT_NEAR(luminanceFromLightness(8, 80), t * 80, 1e-12)
        << "the inverse at L* 8 is (6/29)^3 of the white";
}

// Guards against: the inverse without its segment, which gives a cube of a number near 4/29
// (a luminance far too large) for L* below 8.
TEST(Extremes, Task1_InverseNearBlack) {
    for (double lstar : {0.0, 0.01, 0.5, 3.0, 7.99})
        EXPECT_NEAR(luminanceFromLightness(lstar, 80), 80 * lstar / std::pow(29.0 / 3, 3), 1e-12)
            << "below L* 8 the inverse is Y = Yn L* / 903.3 (L* " << lstar
            << "): invert f's straight segment (reread §28.9)";
}

// Guards against: L* that misses 100 at the white (a constant rounded, 903 for 903.3 used above
// the threshold) or stops at 100 for a luminance above the white's.
TEST(Extremes, Task1_NearWhite) {
    EXPECT_NEAR(lightness(80, 80), 100, 1e-12) << "the white is L* 100 exactly";
    EXPECT_NEAR(lightness(79.2, 80), lcmsLightness(79.2, 80), kLstarTolerance)
        << "1% below the white";
    EXPECT_NEAR(lightness(160, 80), 116 * std::cbrt(2.0) - 16, 1e-9)
        << "twice the white's luminance is L* 130.15: the formula goes on above 100";
    EXPECT_NEAR(luminanceFromLightness(100, 80), 80, 1e-12) << "L* 100 is the white";
}

// ---------------------------------------------------------------- the Mach band ramp's extremes

// Guards against: a ramp one pixel wide dividing by zero (rampWidth - 1) or leaving no edge.
TEST(Extremes, Task3_RampOnePixelWide) {
    const cg::Image m = machBands(10, 1, 1, 0.2, 0.8); // starts at column 4
    EXPECT_NEAR(grey(m, 4, 0), 0.2, 1e-6) << "column 4 is the last dark one";
    EXPECT_NEAR(grey(m, 5, 0), 0.8, 1e-6) << "column 5 the first light one: a step edge";
    for (int x = 0; x < 10; ++x)
        EXPECT_TRUE(std::isfinite(grey(m, x, 0))) << "no NaN at column " << x;
}

// Guards against: the widest ramp running off the image (start below 0).
TEST(Extremes, Task3_RampAsWideAsAllowed) {
    const cg::Image m = machBands(10, 1, 9, 0.0, 0.9); // starts at column 0, ends at 9
    EXPECT_NEAR(grey(m, 0, 0), 0.0, 1e-6);
    EXPECT_NEAR(grey(m, 9, 0), 0.9, 1e-6);
    EXPECT_NEAR(grey(m, 3, 0), 0.3, 1e-6) << "column 3 is a third of the way up";
}

// Guards against: a light side darker than the dark one clamped the wrong way (a ramp down).
TEST(Extremes, Task3_RampDown) {
    const cg::Image m = machBands(20, 1, 8, 0.9, 0.1);
    EXPECT_NEAR(grey(m, 6, 0), 0.9, 1e-6) << "a ramp may go down: column 6 is `dark` (0.9)";
    EXPECT_NEAR(grey(m, 10, 0), 0.5, 1e-6);
    EXPECT_NEAR(grey(m, 14, 0), 0.1, 1e-6);
}

// ---------------------------------------------------------------- banding at 8 and 10 bits

// Guards against: banding counted in luminance (100 ΔY / Yn) rather than in L*: an 8-bit
// linear ramp then shows no visible step at all, though its darkest steps are 3.5 L* each.
TEST(Extremes, Task5_EightBitLinearBanding) {
    const std::vector<double> r = quantizedRamp(8, Encoding::Linear, 80);
    const Steps want = lcmsSteps(r, 80, 1.0);
    const Steps got = visibleSteps(r, 80, 1.0);
    EXPECT_GT(want.visible, 10) << "the reference itself: an 8-bit linear ramp bands near black";
    EXPECT_EQ(got.visible, want.visible)
        << "visible steps of an 8-bit linear ramp: measure the steps in L*, not in luminance "
           "(reread §28.4.1, §28.12)";
    EXPECT_NEAR(got.largestLstar, want.largestLstar, kLstarTolerance)
        << "its largest step (code 0 to 1), in L*";
}

// Guards against: the same mistake hidden by sRGB's curve: the codes' steps are below 1 L*
// everywhere, in L*, and the count must say so.
TEST(Extremes, Task5_EightBitSrgbBanding) {
    const std::vector<double> r = quantizedRamp(8, Encoding::Srgb, 80);
    const Steps want = lcmsSteps(r, 80, 1.0), got = visibleSteps(r, 80, 1.0);
    EXPECT_EQ(got.visible, want.visible)
        << "visible steps of an 8-bit sRGB ramp, measured in L* (reread §28.12)";
    EXPECT_NEAR(got.largestLstar, want.largestLstar, kLstarTolerance);
}

// Guards against: a count that loses the near-black steps at 10 bits, where only a few steps of
// a linear ramp are still above half a just-noticeable difference.
TEST(Extremes, Task5_TenBitBanding) {
    for (Encoding e : {Encoding::Linear, Encoding::Srgb}) {
        const std::vector<double> r = quantizedRamp(10, e, 80);
        // Half a just-noticeable step: a 10-bit linear ramp's darkest steps are 0.88 L*.
        const Steps want = lcmsSteps(r, 80, 0.5), got = visibleSteps(r, 80, 0.5);
        EXPECT_EQ(got.visible, want.visible)
            << "visible steps of a 10-bit " << encodingName(e)
            << " ramp, measured in L* (reread §28.4.1)";
        EXPECT_NEAR(got.largestLstar, want.largestLstar, kLstarTolerance);
    }
}

// Guards against: a flat ramp (two equal values) counted as a visible step.
TEST(Extremes, Task5_FlatRampHasNoSteps) {
    const Steps s = visibleSteps({40, 40, 40}, 80, 0.5);
    EXPECT_EQ(s.visible, 0) << "equal neighbours are no step";
    EXPECT_EQ(s.largestLstar, 0);
}

// ---------------------------------------------------------------- refused input

namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();
} // namespace

TEST(BadInput, Task1_RefusesABadWhiteOrLuminance) {
    expectRefused([] { lightness(10, 0); }, "white", "a white of 0 cd/m^2");
    expectRefused([] { lightness(10, -80); }, "white", "a negative white");
    expectRefused([] { lightness(10, kInf); }, "white", "an infinite white");
    expectRefused([] { lightness(-1, 80); }, "luminance", "a negative luminance");
    expectRefused([] { lightness(kNaN, 80); }, "luminance", "a NaN luminance");
    expectRefused([] { luminanceFromLightness(-5, 80); }, "L*", "a negative L*");
    expectRefused([] { luminanceFromLightness(kNaN, 80); }, "L*", "a NaN L*");
    expectRefused([] { luminanceFromLightness(50, 0); }, "white", "a white of 0 cd/m^2");
}

TEST(BadInput, Task2_RefusesTooFewSteps) {
    expectRefused([] { ramp(1, Spacing::Lightness, 80); }, "2 steps", "a ramp of 1 step");
    expectRefused([] { ramp(0, Spacing::Luminance, 80); }, "2 steps", "a ramp of 0 steps");
    expectRefused([] { ramp(4, Spacing::Luminance, 0); }, "white", "a white of 0");
}

TEST(BadInput, Task3_RefusesABadRamp) {
    expectRefused([] { machBands(10, 1, 0, 0.1, 0.9); }, "ramp", "a ramp 0 pixels wide");
    expectRefused([] { machBands(10, 1, 10, 0.1, 0.9); }, "ramp", "a ramp as wide as the image");
    expectRefused([] { machBands(0, 1, 1, 0.1, 0.9); }, "", "an image 0 pixels wide");
    expectRefused([] { machBands(10, 1, 4, -0.1, 0.9); }, "", "a negative grey");
    expectRefused([] { machBands(10, 1, 4, 0.1, kNaN); }, "", "a NaN grey");
}

TEST(BadInput, Task4_RefusesBadStimuli) {
    expectRefused([] { simultaneousContrast(2, 0.2, 0.1, 0.9); }, "", "squares of 2 pixels");
    expectRefused([] { simultaneousContrast(9, 1.5, 0.1, 0.9); }, "", "a patch brighter than 1");
    expectRefused([] { brightnessStripes(40, 2, 1); }, "period", "a period of 1");
    expectRefused([] { brightnessStripes(40, 2, 21); }, "period", "a period over width / 2");
}

TEST(BadInput, Task5_RefusesBadRamps) {
    expectRefused([] { visibleSteps({40}, 80, 1); }, "2", "a ramp of one value");
    expectRefused([] { visibleSteps({0, 40}, 80, 0); }, "just-noticeable", "a jnd of 0");
    expectRefused([] { visibleSteps({0, 40}, 0, 1); }, "white", "a white of 0");
}
