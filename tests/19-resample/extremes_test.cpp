// Lab 19-resample: Extremes (factors a hair from 1, a 1000:1 shrink, 1-pixel images, odd sizes
// at non-integer ratios) and the refusals of bad arguments (BadInput). Each test names the
// failure it guards against.
#include "support.h"

#include <numbers>

using namespace resampletest;

// Guards against: centres off by a small constant at factors near 1, where the half-pixel shift
// is (1 - in/out)/2 = 5e-4 of a pixel, and a scale that jumps at 1. 1000 -> 1001 (scale 1) and
// 1000 -> 999 (scale 1000/999). Tent and mitchell reproduce a linear signal exactly at scale 1
// (their weights' first moment is 0 at every phase), so a ramp f[j] = j enlarged comes back as
// u(i) away from the clamped ends; and every shared kernel against OpenImageIO, on a slow wave
// (its float positions are off by up to 1e-4 pixel at 1000 pixels: a slow wave keeps that below
// the tolerance).
TEST(Extremes, Task4_FactorsNearOne) {
    Signal ramp(1000);
    for (size_t j = 0; j < ramp.size(); ++j)
        ramp[j] = double(j);
    for (Filter f : {Filter::Tent, Filter::Mitchell}) {
        const Signal got = resample1D(ramp, 1001, cg::Kernel{f}, Border::Clamp);
        ASSERT_EQ(got.size(), 1001u) << "(§19.2)";
        for (int i = 0; i < 1001; ++i) {
            const double u = (i + 0.5) * 1000.0 / 1001.0 - 0.5;
            if (u < 2 || u > 997) continue; // within mitchell's reach of the clamped ends
            ASSERT_NEAR(got[size_t(i)], u, 1e-9)
                << cg::Kernel{f}.name() << ", 1000 -> 1001, output " << i
                << ": a ramp should come back as the input position u = (i + 1/2) in / out - 1/2 "
                   "= "
                << u << "; centres off by a constant: the half-pixel shift is off by (1 - in / "
                << "out) / 2 (Task 19.1) (§19.2)";
        }
    }
    Signal wave(1000);
    for (size_t j = 0; j < wave.size(); ++j)
        wave[j] = 0.5 + 0.4 * std::sin(2 * std::numbers::pi * (j + 0.5) / 160.0);
    cg::Grid in(1000, 1);
    in.values = wave;
    for (int out : {1001, 999})
        for (Filter f : kSharedFilters) {
            if (f == Filter::Box) continue; // ties at |x| = 1/2 at these ratios (support.h)
            cg::Grid got(out, 1);
            got.values = resample1D(wave, out, cg::Kernel{f}, Border::Clamp);
            const Difference d = largestDifference(got, oiioResize(in, out, 1, f));
            EXPECT_LE(d.largest, kOiioTolerance)
                << cg::Kernel{f}.name() << ", 1000 -> " << out
                << " against OpenImageIO: " << oiioHint(d, got, 1000, 1);
        }
}

// Guards against: a 1000:1 shrink that runs out of taps or loses precision. 1000 samples of a
// ramp to 1: the centre is 499.5 and the kernel (2000 to 6000 taps wide, clamped past the ends)
// is symmetric about it, so the result is 499.5 exactly; and against OpenImageIO on a grid.
TEST(Extremes, Task5_ThousandToOne) {
    Signal ramp(1000);
    for (size_t j = 0; j < ramp.size(); ++j)
        ramp[j] = double(j);
    for (Filter f : cg::kFilters) {
        const Signal got = resample1D(ramp, 1, cg::Kernel{f}, Border::Clamp);
        ASSERT_EQ(got.size(), 1u) << "(§19.3)";
        EXPECT_NEAR(got[0], 499.5, 1e-8)
            << cg::Kernel{f}.name() << ": 1000 samples of j to 1, got " << got[0]
            << "; the one output centre is 499.5 (Task 19.1) and the widened kernel symmetric "
               "about it (§19.3)";
    }
    const cg::Grid in = randomGrid(1000, 3, 1907);
    for (Filter f : kSharedFilters) {
        const cg::Grid got = resize(in, 1, 1, cg::Kernel{f}, Border::Clamp);
        const Difference d = largestDifference(got, oiioResize(in, 1, 1, f));
        EXPECT_LE(d.largest, kOiioTolerance)
            << cg::Kernel{f}.name()
            << ", 1000 x 3 -> 1 x 1 against OpenImageIO: " << oiioHint(d, got, 1000, 3);
    }
}

// Guards against: 1-pixel images: division by a size of 1, an empty weight list, or a kernel
// that reads nothing. 1 x 1 stays itself; enlarged it is a constant; 9 x 1 shrunk to 1 x 1 is
// the weighted mean (OpenImageIO's).
TEST(Extremes, Task5_OnePixelImages) {
    cg::Grid one(1, 1, 0.3);
    for (Filter f : cg::kFilters) {
        const cg::Grid same = resize(one, 1, 1, cg::Kernel{f}, Border::Clamp);
        ASSERT_EQ(same.values.size(), 1u) << "(§19.2)";
        EXPECT_NEAR(same.values[0], 0.3, 1e-12) << cg::Kernel{f}.name() << ": 1 x 1 to 1 x 1";
        const cg::Grid big = resize(one, 7, 5, cg::Kernel{f}, Border::Clamp);
        ASSERT_EQ(big.values.size(), 35u) << "(§19.2)";
        for (double v : big.values)
            ASSERT_NEAR(v, 0.3, 1e-12)
                << cg::Kernel{f}.name() << ": one pixel enlarged is a constant picture; "
                << "normalized weights over the clamped border (§19.2, §19.4)";
    }
    const cg::Grid row = randomGrid(9, 1, 1908);
    for (Filter f : kSharedFilters) {
        const cg::Grid got = resize(row, 1, 1, cg::Kernel{f}, Border::Clamp);
        const Difference d = largestDifference(got, oiioResize(row, 1, 1, f));
        EXPECT_LE(d.largest, kOiioTolerance)
            << cg::Kernel{f}.name()
            << ", 9 x 1 -> 1 x 1 against OpenImageIO: " << oiioHint(d, got, 9, 1);
    }
}

// Guards against: pixel centres misplaced at non-integer ratios between odd sizes, where a
// half-pixel shift no longer hides in symmetry (7 -> 3, 7 -> 13, 13 -> 5, 11 -> 4, 5 -> 13),
// against OpenImageIO (no box: these ratios put taps at its ties; support.h).
TEST(Extremes, Task5_OddSizesNonIntegerRatios) {
    const cg::Grid in7 = randomGrid(7, 13, 1909);
    const cg::Grid in11 = randomGrid(11, 5, 1910);
    for (Filter f : {Filter::Tent, Filter::Mitchell, Filter::Lanczos3})
        for (const auto& [in, w, h] : {std::tuple{&in7, 3, 5}, std::tuple{&in7, 13, 3},
                                       std::tuple{&in11, 4, 3}, std::tuple{&in11, 25, 13}}) {
            const cg::Grid got = resize(*in, w, h, cg::Kernel{f}, Border::Clamp);
            const Difference d = largestDifference(got, oiioResize(*in, w, h, f));
            EXPECT_LE(d.largest, kOiioTolerance)
                << cg::Kernel{f}.name() << ", " << in->width << " x " << in->height << " -> " << w
                << " x " << h
                << " against OpenImageIO: " << oiioHint(d, got, in->width, in->height);
        }
}

// Guards against: the border read wrongly when the kernel reaches far past a small image (a
// 3-pixel image shrunk to 1 by lanczos3 reads 8 samples past each end): each mode against the
// sum written out with the framework's border indexing.
TEST(Extremes, Task4_KernelFarPastTheEnds) {
    const Signal s = {0.2, 0.9, 0.4};
    for (Border b : cg::kBorders)
        for (int out : {1, 2}) {
            const Signal got = resample1D(s, out, cg::Kernel{Filter::Lanczos3}, b);
            ASSERT_EQ(got.size(), size_t(out)) << "(§19.3)";
            for (int i = 0; i < out; ++i) {
                const double u = (i + 0.5) * 3.0 / out - 0.5, sc = 3.0 / out;
                double sum = 0, acc = 0;
                for (long j = long(std::ceil(u - 3 * sc)); j <= long(std::floor(u + 3 * sc)); ++j) {
                    const double k = cg::Kernel{Filter::Lanczos3}((double(j) - u) / sc);
                    sum += k;
                    acc += k * cg::sampleAt(s, j, b);
                }
                EXPECT_NEAR(got[size_t(i)], acc / sum, 1e-12)
                    << cg::borderName(b) << ", 3 -> " << out << ": read every tap through the "
                    << "border mode (cg::sampleAt), however far outside (§19.4)";
            }
        }
}

// ---------------------------------------------------------------- BadInput

TEST(BadInput, Task1_BadSizesOrIndex) {
    using cg::testing::expectRefused;
    expectRefused([] { sourcePosition(0, 0, 4); }, "an input of 0 samples");
    expectRefused([] { sourcePosition(0, 4, 0); }, "an output of 0 samples");
    expectRefused([] { sourcePosition(4, 4, 4); }, "output index 4 of 4");
    expectRefused([] { sourcePosition(-1, 4, 4); }, "output index -1");
}

TEST(BadInput, Task2_BadSizes) {
    using cg::testing::expectRefused;
    expectRefused([] { kernelScale(0, 4); }, "an input of 0 samples");
    expectRefused([] { kernelScale(4, -2); }, "an output of -2 samples");
}

TEST(BadInput, Task3_BadSizesOrIndex) {
    using cg::testing::expectRefused;
    const cg::Kernel k{Filter::Tent};
    expectRefused([&] { weightsFor(k, 0, 0, 3); }, "an input of 0 samples");
    expectRefused([&] { weightsFor(k, 3, 5, 3); }, "output index 3 of 3");
}

TEST(BadInput, Task4_EmptySignalOrNoOutput) {
    using cg::testing::expectRefused;
    const cg::Kernel k{Filter::Tent};
    expectRefused([&] { resample1D({}, 3, k, Border::Clamp); }, "an empty signal");
    expectRefused([&] { resample1D({1.0}, 0, k, Border::Clamp); }, "an output of 0 samples");
}

TEST(BadInput, Task5_EmptyImageOrNoOutput) {
    using cg::testing::expectRefused;
    const cg::Kernel k{Filter::Tent};
    expectRefused([&] { resize(cg::Grid(0, 4), 2, 2, k, Border::Clamp); }, "a 0 x 4 image");
    expectRefused([&] { resize(cg::Grid(3, 3), 0, 2, k, Border::Clamp); }, "a width of 0");
    expectRefused([&] { resize(cg::Grid(3, 3), 2, -1, k, Border::Clamp); }, "a height of -1");
}
