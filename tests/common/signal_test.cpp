// cg/signal.h and cg/border.h: the border modes by worked indices, the kernel table against
// closed forms and its integrals by quadrature, the zone plate's local frequency, and the
// aliasing measure on point-sampled and flat plates.
#include "cg/border.h"
#include "cg/error.h"
#include "cg/signal.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace {

using cg::Border;

// n = 4: indices -9 ... 9 by hand. Wrap has period 4; mirror has period 8, the signal then its
// reverse: 0 1 2 3 3 2 1 0.
TEST(Border, WorkedIndices) {
    const long wrap[19] = {3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1};
    const long mirror[19] = {0, 0, 1, 2, 3, 3, 2, 1, 0, 0, 1, 2, 3, 3, 2, 1, 0, 0, 1};
    for (long i = -9; i <= 9; ++i) {
        const bool in = i >= 0 && i < 4;
        EXPECT_EQ(cg::borderIndex(i, 4, Border::Zero), in ? i : -1) << i;
        EXPECT_EQ(cg::borderIndex(i, 4, Border::Clamp), in ? i : (i < 0 ? 0 : 3)) << i;
        EXPECT_EQ(cg::borderIndex(i, 4, Border::Wrap), wrap[i + 9]) << i;
        EXPECT_EQ(cg::borderIndex(i, 4, Border::Mirror), mirror[i + 9]) << i;
    }
}

// One sample: every mode but zero gives it for every index; far outside (a billion away) too.
TEST(Border, OneSampleAndFarOutside) {
    for (Border b : {Border::Clamp, Border::Wrap, Border::Mirror})
        for (long i : {-1000000000L, -1L, 0L, 1L, 7L, 1000000000L})
            EXPECT_EQ(cg::borderIndex(i, 1, b), 0) << cg::borderName(b) << " " << i;
    EXPECT_EQ(cg::borderIndex(-1000000001L, 5, Border::Wrap),
              4); // -1000000001 = -200000001 * 5 + 4
    EXPECT_EQ(cg::borderIndex(1000000003L, 5, Border::Mirror), 3); // 1000000003 mod 10 = 3
    EXPECT_THROW(cg::borderIndex(0, 0, Border::Clamp), cg::InputError);
    // Beyond int (OpenImageIO indexes in int): brought within a period first, never overflowed.
    EXPECT_EQ(cg::borderIndex(-1000000000007L, 4, Border::Wrap), 1); // -250000000002 * 4 + 1
    EXPECT_EQ(cg::borderIndex(1000000000039L, 4, Border::Mirror), 0); // mod 8 = 7: 8 - 1 - 7
    EXPECT_EQ(cg::borderIndex(1000000000039L, 4, Border::Clamp), 3);
    EXPECT_EQ(cg::borderIndex(-1000000000039L, 4, Border::Zero), -1);
    EXPECT_THROW(cg::borderIndex(0, 2000000000L, Border::Wrap), cg::InputError);
    const std::vector<double> s = {1, 2, 3};
    EXPECT_EQ(cg::sampleAt(s, -1, Border::Zero), 0.0);
    EXPECT_EQ(cg::sampleAt(s, -1, Border::Mirror), 1.0);
    cg::Grid g(2, 3, 0.0);
    g.at(1, 2) = 5;
    EXPECT_EQ(cg::sampleAt(g, 3, -1, Border::Wrap), 5.0);
    EXPECT_EQ(cg::sampleAt(g, 1, 3, Border::Zero), 0.0);
}

TEST(Border, Names) {
    for (Border b : cg::kBorders)
        EXPECT_EQ(cg::parseBorder(cg::borderName(b)), b);
    EXPECT_THROW(cg::parseBorder("reflect"), cg::InputError);
}

// Values by hand: box 1 inside, 1/2 on the edge; tent 1 - |x|; the gaussian's peak 1 / (s sqrt
// 2 pi) = 0.797885; mitchell (B = C = 1/3) is 16/18 at 0 and 1/18 at 1; lanczos3 1 at 0 and 0 at
// every other integer.
TEST(Kernel, WorkedValues) {
    const cg::Kernel box{cg::Filter::Box}, tent{cg::Filter::Tent}, gauss{cg::Filter::Gaussian},
        mitchell{cg::Filter::Mitchell}, lanczos{cg::Filter::Lanczos3};
    EXPECT_EQ(box(0.25), 1.0);
    EXPECT_EQ(box(-0.5), 0.5);
    EXPECT_EQ(box(0.5), 0.5);
    EXPECT_EQ(box(0.5000001), 0.0);
    EXPECT_EQ(tent(0.25), 0.75);
    EXPECT_EQ(tent(-1.5), 0.0);
    EXPECT_NEAR(gauss(0), 1 / (0.5 * std::sqrt(2 * std::numbers::pi)), 1e-15);
    EXPECT_NEAR(gauss(0.5), gauss(0) * std::exp(-0.5), 1e-15);
    EXPECT_EQ(gauss(1.6), 0.0);
    EXPECT_NEAR(mitchell(0), 16.0 / 18, 1e-15);
    EXPECT_NEAR(mitchell(1), 1.0 / 18, 1e-15);
    EXPECT_NEAR(mitchell(-1), 1.0 / 18, 1e-15);
    EXPECT_NEAR(mitchell(1.999999), 0.0, 1e-12);
    EXPECT_EQ(lanczos(0), 1.0);
    for (int k = 1; k <= 4; ++k)
        EXPECT_NEAR(lanczos(k), 0.0, 1e-16) << k;
    EXPECT_EQ(lanczos(std::nan("")), 0.0);
    EXPECT_EQ(cg::kernelNamed("mitchell").filter, cg::Filter::Mitchell);
    EXPECT_THROW(cg::kernelNamed("sinc"), cg::InputError);
}

// integral() against a fine midpoint sum over the support (error below 1e-9 for these), and
// symmetry.
TEST(Kernel, IntegralsAndSymmetry) {
    for (cg::Filter f : cg::kFilters) {
        const cg::Kernel k{f};
        const int n = 2000000;
        const double r = k.radius(), h = 2 * r / n;
        double sum = 0;
        for (int i = 0; i < n; ++i)
            sum += k(-r + (i + 0.5) * h);
        EXPECT_NEAR(k.integral(), sum * h, 1e-9) << k.name();
        for (double x : {0.1, 0.5, 0.77, 1.3, 2.2})
            EXPECT_EQ(k(x), k(-x)) << k.name() << " at " << x;
    }
    EXPECT_NEAR(cg::Kernel{cg::Filter::Lanczos3}.integral(), 0.99706, 1e-5);
}

// The local frequency is F r / R: at the Nyquist radius the phase's derivative is pi per pixel.
TEST(ZonePlate, LocalFrequency) {
    const cg::ZonePlate z{128, 1.0};
    EXPECT_EQ(z.nyquistRadius(), 32.0);
    EXPECT_EQ(z.localFrequency(64), 1.0);
    EXPECT_EQ(z(64, 64), 1.0); // the centre is white
    // Two points a small step apart on a ray at r = 32: the phase advances pi per pixel.
    const double phase = std::numbers::pi * 1.0 / 64;
    const double dphase = phase * ((32.001 * 32.001) - (31.999 * 31.999)) / 0.002;
    EXPECT_NEAR(dphase, std::numbers::pi, 1e-9);
}

// Point sampling keeps everything, so both measures are near 1; a flat grey grid aliases
// nothing and keeps nothing.
TEST(ZonePlate, AliasingOfPointSamplesAndOfGrey) {
    const cg::ZonePlate z{128, 1.0};
    cg::Grid g(128, 128);
    for (int y = 0; y < 128; ++y)
        for (int x = 0; x < 128; ++x)
            g.at(x, y) = z(x + 0.5, y + 0.5);
    const cg::AliasingMeasure m = cg::measureAliasing(g, z);
    EXPECT_NEAR(m.aliased, 1.0, 0.1);
    EXPECT_NEAR(m.passband, 1.0, 0.15);
    EXPECT_GT(m.aliasedPixels, 128 * 128 / 2);
    const cg::AliasingMeasure grey = cg::measureAliasing(cg::Grid(128, 128, 0.5), z);
    EXPECT_EQ(grey.aliased, 0.0);
    EXPECT_EQ(grey.passband, 0.0);
    EXPECT_THROW(cg::measureAliasing(cg::Grid(64, 128), z), cg::InputError);
}

TEST(Grid, ToImage) {
    cg::Grid g(2, 1);
    g.at(0, 0) = -1;
    g.at(1, 0) = 0.25;
    const cg::Image im = cg::toImage(g);
    EXPECT_EQ(im.rgb(0, 0).x, 0.0f);
    EXPECT_EQ(im.rgb(1, 0).y, 0.25f);
    EXPECT_THROW(cg::Grid(-1, 2), cg::InputError);
}

TEST(Signal, SideBySideCentresAndSpacesThePanels) {
    const cg::Grid tall(2, 3, 0.0), flat(3, 1, 0.5);
    const cg::Grid g = cg::sideBySide({tall, flat});
    ASSERT_EQ(g.width, 2 + 2 + 3);
    ASSERT_EQ(g.height, 3);
    EXPECT_EQ(g.at(1, 2), 0.0);  // the tall panel, whole
    EXPECT_EQ(g.at(2, 1), 1.0);  // the gap, white
    EXPECT_EQ(g.at(4, 1), 0.5);  // the flat panel, on the middle row
    EXPECT_EQ(g.at(4, 0), 1.0);  // above it, white
    EXPECT_EQ(cg::sideBySide({}).width, 0);
    EXPECT_EQ(cg::sideBySide({tall, tall}, 0).width, 4);
}

} // namespace
