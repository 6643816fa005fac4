// Lab 05-perception: unit and image tests. L* is held against LittleCMS 2 (cmsXYZ2Lab,
// cmsLab2XYZ) with a D65 white to 1e-9 L*; the stimuli's pixels against their definitions in
// perception.h; the pictures against references from the solution.
#include "support.h"

using namespace perception;
using namespace ptest;

namespace {
const char* kLstarHint = "L* = 116 f(Y / Yn) - 16 with f a cube root above (6/29)^3 and a "
                         "straight segment below (reread §28.9)";
const char* kImageHint = "compare your picture with the reference beside it (diff.png); "
                         "reread the task's definition in perception.h";
} // namespace

// ---------------------------------------------------------------- Task 05.1

TEST(Unit, Task1_LightnessMatchesLittleCms) {
    for (double white : {1.0, 80.0, 250.0})
        for (double y : {0.0, 0.0001, 0.002, 0.008856, 0.01, 0.05, 0.18, 0.4, 0.75, 1.0})
            EXPECT_NEAR(lightness(y * white, white), lcmsLightness(y * white, white),
                        kLstarTolerance)
                << "L* of " << y * white << " cd/m^2 under a white of " << white
                << " cd/m^2 differs from LittleCMS's cmsXYZ2Lab: " << kLstarHint;
}

TEST(Unit, Task1_KnownLightnesses) {
    // Worked by hand: the white is 100; (66/116)^3 = 0.184187... of it is 50 (middle grey);
    // black is 0.
    EXPECT_NEAR(lightness(80, 80), 100, 1e-12) << "the white should have L* 100: " << kLstarHint;
    EXPECT_NEAR(lightness(80 * std::pow(66.0 / 116, 3), 80), 50, 1e-12)
        << "0.1842 of the white should have L* 50: " << kLstarHint;
    EXPECT_NEAR(lightness(0, 80), 0, 1e-12) << "black should have L* 0: " << kLstarHint;
}

TEST(Unit, Task1_RelativeToWhite) {
    // L* depends on Y / Yn only: the same ratio under whites of 1, 80 and 1000 cd/m^2.
    for (double ratio : {0.004, 0.2, 0.6})
        for (double white : {1.0, 80.0, 1000.0})
            EXPECT_NEAR(lightness(ratio * white, white), lcmsLightness(ratio, 1), kLstarTolerance)
                << "L* of " << ratio << " of a white of " << white
                << " cd/m^2 changed with the white: take the cube root of Y / Yn, relative to the "
                   "white, not of the luminance in cd/m^2 (reread §28.9)";
}

TEST(Unit, Task1_InverseMatchesLittleCms) {
    for (double white : {1.0, 80.0, 250.0})
        for (double lstar : {0.0, 0.5, 4.0, 8.0, 8.5, 25.0, 50.0, 90.0, 100.0})
            EXPECT_NEAR(luminanceFromLightness(lstar, white), lcmsLuminance(lstar, white),
                        1e-12 * white)
                << "the luminance of L* " << lstar << " under " << white
                << " cd/m^2 differs from LittleCMS's cmsLab2XYZ: invert 116 f - 16, then f "
                   "(a cube above 6/29, the straight segment below; reread §28.9)";
}

TEST(Unit, Task1_RoundTrip) {
    for (double y = 0; y <= 80; y += 0.37)
        EXPECT_NEAR(luminanceFromLightness(lightness(y, 80), 80), y, 1e-11)
            << "L* and its inverse should undo each other at " << y << " cd/m^2 (reread §28.9)";
}

// ---------------------------------------------------------------- Task 05.2

TEST(Unit, Task2_LuminanceRampEven) {
    const std::vector<double> r = ramp(5, Spacing::Luminance, 80);
    ASSERT_EQ(r.size(), 5u) << "a ramp of 5 steps should have 5 values";
    for (int i = 0; i < 5; ++i)
        EXPECT_NEAR(r[std::size_t(i)], 20.0 * i, 1e-12)
            << "a ramp even in luminance goes 0, 20, 40, 60, 80 cd/m^2 (reread §28.4.1)";
}

TEST(Unit, Task2_LightnessRampEvenInLstar) {
    const int n = 11;
    const std::vector<double> r = ramp(n, Spacing::Lightness, 80);
    ASSERT_EQ(r.size(), std::size_t(n)) << "a ramp of 11 steps should have 11 values";
    for (int i = 0; i < n; ++i)
        EXPECT_NEAR(lcmsLightness(r[std::size_t(i)], 80), 10.0 * i, 1e-9)
            << "step " << i << " of a ramp even in L* should have L* " << 10 * i
            << " (by LittleCMS): the ramp is not even in L*: make it even in L* and convert "
               "each value with Task 05.1's inverse, not even in luminance or in encoded "
               "values (reread §28.4.1, §28.9)";
}

TEST(Unit, Task2_EndsAtBlackAndWhite) {
    for (Spacing s : {Spacing::Luminance, Spacing::Lightness}) {
        const std::vector<double> r = ramp(7, s, 250);
        ASSERT_EQ(r.size(), 7u);
        EXPECT_NEAR(r.front(), 0, 1e-12) << "a ramp starts at black";
        EXPECT_NEAR(r.back(), 250, 1e-9) << "a ramp ends at the white";
        for (std::size_t i = 1; i < r.size(); ++i)
            EXPECT_GT(r[i], r[i - 1]) << "a ramp rises at every step";
    }
}

// ---------------------------------------------------------------- Task 05.3

TEST(Unit, Task3_MachBandEdges) {
    // width 20, ramp 8 wide: it starts at column (20 - 8) / 2 = 6 and ends at column 14.
    const cg::Image m = machBands(20, 3, 8, 0.1, 0.9);
    ASSERT_EQ(m.width, 20);
    ASSERT_EQ(m.height, 3);
    const int s = 6;
    struct Expected {
        int x;
        double y;
    };
    for (const Expected& e : {Expected{s - 1, 0.1}, Expected{s, 0.1}, Expected{s + 1, 0.2},
                              Expected{s + 4, 0.5}, Expected{s + 7, 0.8}, Expected{s + 8, 0.9},
                              Expected{s + 9, 0.9}})
        EXPECT_NEAR(grey(m, e.x, 1), e.y, 1e-6)
            << "column " << e.x << " of the Mach bands: the ramp's edges are off by one: column "
            << s << " = (width - rampWidth) / 2 is the last dark one, column " << s + 8
            << " the first light one (reread §5.2 and perception.h)";
}

TEST(Unit, Task3_FlatOutsideTheRamp) {
    const cg::Image m = machBands(64, 4, 16, 0.05, 0.6);
    for (int y = 0; y < 4; ++y) {
        for (int x = 0; x <= 24; ++x)
            EXPECT_NEAR(grey(m, x, y), 0.05, 1e-6) << "left of the ramp is flat dark (" << x << ")";
        for (int x = 40; x < 64; ++x)
            EXPECT_NEAR(grey(m, x, y), 0.6, 1e-6) << "right of it is flat light (" << x << ")";
    }
}

// ---------------------------------------------------------------- Task 05.4

TEST(Unit, Task4_PatchOnTwoSurrounds) {
    // size 9: the patch is 3 pixels, from row and column 3 to 5 of each square.
    const cg::Image c = simultaneousContrast(9, 0.3, 0.0, 1.0);
    ASSERT_EQ(c.width, 18);
    ASSERT_EQ(c.height, 9);
    for (int y = 0; y < 9; ++y)
        for (int x = 0; x < 18; ++x) {
            const int local = x % 9;
            const bool patch = local >= 3 && local < 6 && y >= 3 && y < 6;
            const double want = patch ? 0.3 : (x < 9 ? 0.0 : 1.0);
            EXPECT_NEAR(grey(c, x, y), want, 1e-6)
                << "pixel (" << x << ", " << y << ") should be "
                << (patch ? "the patch" : "its square's surround")
                << ": the same patch sits in the middle of both squares (reread §5.4)";
        }
}

TEST(Unit, Task4_StripesAverageToTheirGrey) {
    const cg::Image st = brightnessStripes(40, 2, 5);
    ASSERT_EQ(st.width, 40);
    double sum = 0;
    for (int x = 0; x < 20; ++x) {
        EXPECT_NEAR(grey(st, x, 1), x % 5 == 0 ? 1.0 : 0.0, 1e-6)
            << "column " << x << ": one white column in every 5, starting at column 0";
        sum += grey(st, x, 1);
    }
    for (int x = 20; x < 40; ++x)
        EXPECT_NEAR(grey(st, x, 0), 0.2, 1e-6)
            << "the right half is the stripes' mean, a fifth of white (reread §28.4.1)";
    EXPECT_NEAR(sum / 20, 0.2, 1e-6) << "the stripes' mean luminance should be 1 / period";
}

// ---------------------------------------------------------------- Task 05.5

TEST(Unit, Task5_CountsStepsAgainstLittleCms) {
    // A made-up ramp in cd/m^2 with steps large and small, near black and near white.
    const std::vector<double> r = {0, 0.05, 0.3, 0.31, 2, 8, 8.4, 30, 31, 60, 79, 80};
    const Steps want = lcmsSteps(r, 80, 1.0);
    const Steps got = visibleSteps(r, 80, 1.0);
    EXPECT_EQ(got.visible, want.visible)
        << "steps above 1 L*: measure each step as the difference of the neighbours' L* (Task "
           "05.1) and count those above the just-noticeable difference (reread §28.4.1)";
    EXPECT_NEAR(got.largestLstar, want.largestLstar, kLstarTolerance)
        << "the largest step, in L*";
}

TEST(Unit, Task5_FallingRampCountsToo) {
    const std::vector<double> r = {80, 40, 20, 10, 5};
    const Steps want = lcmsSteps(r, 80, 2.0);
    const Steps got = visibleSteps(r, 80, 2.0);
    EXPECT_EQ(got.visible, want.visible) << "a step down is as visible as a step up: |ΔL*|";
    EXPECT_NEAR(got.largestLstar, want.largestLstar, kLstarTolerance);
}

// ---------------------------------------------------------------- pictures

TEST(Images, Task2_Ramps) {
    cg::testing::expectMatchesReference("ramps", rampsPicture(64, 32, 16, kDisplayWhiteCdM2),
                                        kImageHint);
}
TEST(Images, Task3_MachBands) {
    cg::testing::expectMatchesReference("machbands", machBands(64, 32, 16, 0.05, 0.6),
                                        kImageHint);
}
TEST(Images, Task4_SimultaneousContrast) {
    cg::testing::expectMatchesReference("contrast", simultaneousContrast(32, 0.18, 0.02, 0.7),
                                        kImageHint);
}
TEST(Images, Task4_Stripes) {
    cg::testing::expectMatchesReference("stripes", brightnessStripes(64, 32, 5), kImageHint);
}
