// Hidden variants of lab 05-perception (instructor only: left out of the student release).
// Other whites, sizes and bit depths than the visible tests use, so that a submission that
// special-cases the visible cases loses these points.
#include "../support.h"

using namespace perception;
using namespace ptest;

// An HDR display's white, 1000 cd/m^2, against LittleCMS.
TEST(Hidden, Task1_HdrWhite) {
    for (double y : {0.0, 0.3, 7.0, 9.5, 120.0, 640.0, 1000.0})
        EXPECT_NEAR(lightness(y, 1000), lcmsLightness(y, 1000), kLstarTolerance)
            << "a hidden variant: L* under a 1000 cd/m^2 white";
}

// An odd width: the ramp starts at (21 - 6) / 2 = 7 and ends at 13.
TEST(Hidden, Task3_OddWidth) {
    const cg::Image m = machBands(21, 2, 6, 0.3, 0.6);
    EXPECT_NEAR(grey(m, 7, 0), 0.3, 1e-6) << "a hidden variant: column 7 is the last dark one";
    EXPECT_NEAR(grey(m, 10, 1), 0.45, 1e-6) << "a hidden variant: the middle of the ramp";
    EXPECT_NEAR(grey(m, 13, 0), 0.6, 1e-6) << "a hidden variant: column 13 the first light one";
}

// 12-bit codes, both ways, with a stricter threshold.
TEST(Hidden, Task5_TwelveBits) {
    for (Encoding e : {Encoding::Linear, Encoding::Srgb}) {
        const std::vector<double> r = quantizedRamp(12, e, 80);
        const Steps want = lcmsSteps(r, 80, 0.25), got = visibleSteps(r, 80, 0.25);
        EXPECT_EQ(got.visible, want.visible) << "a hidden variant: 12-bit " << encodingName(e);
    }
}
