// Lab 19-resample: Unit tests (worked values; the resize against OpenImageIO's
// ImageBufAlgo::resize; the aliasing a shrink leaves in a zone plate) and Images (the pictures
// against the references made by the solution). Extremes and bad input are in
// extremes_test.cpp. Test names carry the task id (Task3_ = Task 19.3). Every expected value is
// derived in a comment or computed independently.
#include "support.h"

#include "pictures.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

using namespace resampletest;

namespace resampletest {
// The reference (support.h): OpenImageIO's resize, float pixels, its default filter width.
cg::Grid oiioResize(const cg::Grid& g, int width, int height, Filter f) {
    OIIO::ImageBuf src(OIIO::ImageSpec(g.width, g.height, 1, OIIO::TypeDesc::FLOAT));
    std::vector<float> in(g.values.begin(), g.values.end());
    src.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, in.data());
    OIIO::ImageBuf dst(OIIO::ImageSpec(width, height, 1, OIIO::TypeDesc::FLOAT));
    if (!OIIO::ImageBufAlgo::resize(dst, src, oiioName(f), 0.0f, OIIO::ROI(), 1)) {
        ADD_FAILURE() << "OpenImageIO's resize failed: " << dst.geterror();
        return cg::Grid(width, height);
    }
    std::vector<float> out(size_t(width) * size_t(height));
    dst.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, out.data());
    cg::Grid r(width, height);
    r.values.assign(out.begin(), out.end());
    return r;
}
} // namespace resampletest

// ---------------------------------------------------------------- Task 19.1

// 4 -> 2: output pixel 0 spans input [0, 2), its centre 1, which is input sample 0.5 (sample j
// sits at j, the centre of [j, j + 1)); pixel 1's centre 3 is sample 2.5. 2 -> 4: centres at
// 0.25, 0.75, 1.25, 1.75 of the input's axis, samples -0.25, 0.25, 0.75, 1.25. 3 -> 1: sample 1.
// 5 -> 3, output 2: its centre 2.5 of 3 is 2.5 * 5/3 = 25/6 of the input's axis, sample 11/3.
TEST(Unit, Task1_WorkedPositions) {
    const char* hint = "output pixel i spans [i, i + 1) of its grid, the same stretch of the "
                       "input's: its centre in input samples is (i + 1/2) in / out - 1/2 (§19.2)";
    struct Case {
        int i, in, out;
        double want;
    };
    for (Case c :
         {Case{0, 4, 2, 0.5}, Case{1, 4, 2, 2.5}, Case{0, 2, 4, -0.25}, Case{1, 2, 4, 0.25},
          Case{3, 2, 4, 1.25}, Case{0, 3, 1, 1.0}, Case{2, 5, 3, 11.0 / 3.0}}) {
        const double got = sourcePosition(c.i, c.in, c.out);
        std::string why = hint;
        if (std::fabs(got - (c.want + 0.5)) < 1e-12 ||
            std::fabs(got - c.i * double(c.in) / c.out) < 1e-12)
            why = "off by a half pixel: that is i in / out (or the centre without the - 1/2), the "
                  "classic half-pixel shift, which moves the picture and breaks its symmetry; "
                  "centres map to centres, (i + 1/2) in / out - 1/2 (§19.2)";
        EXPECT_NEAR(got, c.want, 1e-12)
            << "output " << c.i << " of " << c.out << " from " << c.in << " samples. " << why;
    }
}

// The two grids cover the same interval, so the mapping is symmetric about its middle: the
// first and last output centres are mirror images, u(0) + u(out - 1) = in - 1.
TEST(Unit, Task1_CentresAreSymmetric) {
    for (auto [in, out] : {std::pair{7, 3}, std::pair{3, 7}, std::pair{10, 4}, std::pair{1, 5}}) {
        const double sum = sourcePosition(0, in, out) + sourcePosition(out - 1, in, out);
        EXPECT_NEAR(sum, in - 1.0, 1e-12)
            << in << " -> " << out << ": the first and last centres should be mirror images "
            << "about the input's middle; a half-pixel shift moves the picture toward one corner "
               "(§19.2)";
    }
}

// ---------------------------------------------------------------- Task 19.2

TEST(Unit, Task2_WorkedScales) {
    EXPECT_EQ(kernelScale(10, 20), 1.0)
        << "enlarging, the kernel interpolates the input at its own spacing: scale 1 (a wider "
           "one blurs, a narrower one leaves gaps between the samples) (§19.2)";
    EXPECT_EQ(kernelScale(10, 10), 1.0) << "the same size: scale 1 (§19.2)";
    EXPECT_EQ(kernelScale(20, 5), 4.0)
        << "shrinking by 4, the kernel is widened by 4 so that it band-limits to the output's "
           "Nyquist frequency (§19.3, §19.5.1)";
    EXPECT_NEAR(kernelScale(7, 3), 7.0 / 3.0, 1e-15)
        << "shrinking by 7/3, a non-integer factor (§19.3)";
}

// ---------------------------------------------------------------- Task 19.3

// Tent, 2 -> 4, output 0: u = -0.25, s = 1, j from ceil(-1.25) = -1 to floor(0.75) = 0, weights
// tent(-0.75) = 0.25 and tent(0.25) = 0.75, summing to 1. Box, 4 -> 2, output 0: u = 0.5, s = 2,
// reach 1, j = 0 and 1, box(-0.25) = box(0.25) = 1, divided by 2.
TEST(Unit, Task3_WorkedWeights) {
    const Weights tent = weightsFor(cg::Kernel{Filter::Tent}, 0, 2, 4);
    EXPECT_EQ(tent.first, -1) << "the first index is ceil(u - radius s) (§19.4)";
    ASSERT_EQ(tent.weights.size(), 2u) << "the j with |j - u| <= radius s (§19.4)";
    EXPECT_NEAR(tent.weights[0], 0.25, 1e-12) << "kernel((j - u) / s) / sum (§19.4)";
    EXPECT_NEAR(tent.weights[1], 0.75, 1e-12) << "kernel((j - u) / s) / sum (§19.4)";
    const Weights box = weightsFor(cg::Kernel{Filter::Box}, 0, 4, 2);
    EXPECT_EQ(box.first, 0) << "(§19.4)";
    ASSERT_EQ(box.weights.size(), 2u)
        << "shrinking by 2 the box is 2 input samples wide: two taps (§19.3)";
    EXPECT_NEAR(box.weights[0], 0.5, 1e-12)
        << "the box averages the two samples under the output pixel (§19.3)";
    EXPECT_NEAR(box.weights[1], 0.5, 1e-12) << "(§19.3)";
}

// Every kernel, at scales 1 (enlarging) and > 1 (shrinking, integer and not), every output
// sample: the weights must sum to 1. Only the sampled weights' own sum does that: k(x / s) / s
// sums to about 1 but not exactly (exactly only for kernels and phases that happen to tile).
TEST(Unit, Task3_WeightsSumToOne) {
    for (Filter f : cg::kFilters)
        for (auto [in, out] : {std::pair{5, 13}, std::pair{13, 5}, std::pair{12, 4},
                               std::pair{100, 7}, std::pair{3, 3}})
            for (int i = 0; i < out; ++i) {
                const Weights w = weightsFor(cg::Kernel{f}, i, in, out);
                double sum = 0;
                for (double v : w.weights)
                    sum += v;
                ASSERT_NEAR(sum, 1.0, 1e-12)
                    << cg::Kernel{f}.name() << ", " << in << " -> " << out << ", output " << i
                    << ": weights not normalized, they sum to " << sum
                    << "; divide by their own sum, per output sample, so that a constant stays "
                       "constant (§19.4)";
            }
}

// The weights follow the kernel: weight[k] / weight[k'] = kernel(d_k / s) / kernel(d_k' / s),
// computed here from the definition (u and s by hand: 9 -> 4, output 1: u = 1.5 * 9/4 - 0.5 =
// 2.875, s = 9/4).
TEST(Unit, Task3_WeightsFollowTheKernel) {
    const cg::Kernel k{Filter::Mitchell};
    const double u = 2.875, s = 2.25;
    const Weights w = weightsFor(k, 1, 9, 4);
    const long first = long(std::ceil(u - 2 * s)), last = long(std::floor(u + 2 * s));
    EXPECT_EQ(w.first, first) << "ceil(u - radius s), u = 2.875, s = 9/4 (§19.3-19.4)";
    ASSERT_EQ(long(w.weights.size()), last - first + 1)
        << "every j from ceil(u - radius s) to floor(u + radius s) (§19.4)";
    double sum = 0;
    for (long j = first; j <= last; ++j)
        sum += k((double(j) - u) / s);
    for (long j = first; j <= last; ++j)
        EXPECT_NEAR(w.weights[size_t(j - first)], k((double(j) - u) / s) / sum, 1e-12)
            << "tap j = " << j << ": kernel((j - u) / s) / sum, the kernel widened by s when "
            << "shrinking (§19.3)";
}

// ---------------------------------------------------------------- Task 19.4

// Tent at scale 1 is linear interpolation, which reproduces a linear signal exactly away from
// the ends (where the clamp bends it): f[j] = j enlarged 5 -> 17 gives u(i) itself.
TEST(Unit, Task4_EnlargedRampStaysARamp) {
    const Signal ramp = {0, 1, 2, 3, 4};
    const Signal got = resample1D(ramp, 17, cg::Kernel{Filter::Tent}, Border::Clamp);
    ASSERT_EQ(got.size(), 17u) << "outSize samples (§19.2)";
    for (int i = 0; i < 17; ++i) {
        const double u = (i + 0.5) * 5.0 / 17.0 - 0.5;
        if (u < 0 || u > 4) continue; // the clamped ends
        ASSERT_NEAR(got[size_t(i)], u, 1e-12)
            << "output " << i << ": linear interpolation of a ramp is the ramp, here " << u
            << "; got " << show(got)
            << ". A kernel narrower than one input sample when enlarging (scaled the wrong "
               "way: in / out instead of 1) leaves steps; check Task 19.2 (§19.2)";
    }
}

// A constant stays the constant through every kernel and border mode but zero (normalized
// weights), enlarging and shrinking.
TEST(Unit, Task4_ConstantStaysConstant) {
    for (Filter f : cg::kFilters)
        for (Border b : {Border::Clamp, Border::Wrap, Border::Mirror})
            for (int out : {3, 29}) {
                const Signal got = resample1D(Signal(11, 0.7), out, cg::Kernel{f}, b);
                ASSERT_EQ(got.size(), size_t(out)) << "(§19.2)";
                for (double v : got)
                    ASSERT_NEAR(v, 0.7, 1e-12)
                        << cg::Kernel{f}.name() << ", " << cg::borderName(b) << ", 11 -> " << out
                        << ": got " << show(got)
                        << "; the weights should sum to 1 (Task 19.3) (§19.4)";
            }
}

// A 1D resample is a 1-row resize: against OpenImageIO, each shared kernel.
TEST(Unit, Task4_MatchesOpenImageIO) {
    const Signal s = randomSignal(23, 1904);
    for (Filter f : kSharedFilters)
        for (int out : {9, 61}) {
            cg::Grid in(23, 1);
            in.values = s;
            cg::Grid got(out, 1);
            got.values = resample1D(s, out, cg::Kernel{f}, Border::Clamp);
            const cg::Grid want = oiioResize(in, out, 1, f);
            const Difference d = largestDifference(got, want);
            EXPECT_LE(d.largest, kOiioTolerance)
                << cg::Kernel{f}.name() << ", 23 -> " << out << " samples, against OpenImageIO's "
                << "resize: " << oiioHint(d, got, 23, 1);
        }
}

// ---------------------------------------------------------------- Task 19.5

// Random grids, enlarged, shrunk and both at once (a different factor on each axis), by every
// kernel OpenImageIO shares, against its resize. Two limits of the reference decide the cases:
// its box is 1 at |x| = 1/2, where cg's is 1/2, so the box is compared at integer factors only,
// where no tap lands there; and when x shrinks while y enlarges it cuts y's kernel short (it
// takes y's reach from x's filter width), so no case does that.
TEST(Unit, Task5_MatchesOpenImageIO) {
    struct Case {
        int inW, inH, w, h;
        std::vector<Filter> filters;
    };
    const std::vector<Filter> smooth = {Filter::Tent, Filter::Mitchell, Filter::Lanczos3};
    for (const Case& c :
         {Case{37, 29, 85, 67, smooth}, Case{37, 29, 12, 9, smooth}, Case{37, 29, 74, 10, smooth},
          Case{37, 29, 13, 11, smooth}, Case{36, 24, 72, 48, kSharedFilters},
          Case{36, 24, 12, 8, kSharedFilters}, Case{36, 24, 108, 12, kSharedFilters}}) {
        const cg::Grid in = randomGrid(c.inW, c.inH, 1905 + uint64_t(c.inW));
        for (Filter f : c.filters) {
            const cg::Grid got = resize(in, c.w, c.h, cg::Kernel{f}, Border::Clamp);
            const Difference d = largestDifference(got, oiioResize(in, c.w, c.h, f));
            EXPECT_LE(d.largest, kOiioTolerance)
                << cg::Kernel{f}.name() << ", " << c.inW << " x " << c.inH << " -> " << c.w << " x "
                << c.h << ", against OpenImageIO's resize (largest difference " << d.largest
                << "): " << oiioHint(d, got, c.inW, c.inH);
        }
    }
}

// Rows first, then columns, or columns first: a separable filter gives the same result either
// way, and the same as the 1D resample of each row for a 1-row image.
TEST(Unit, Task5_EachAxisByItsOwnScale) {
    const cg::Grid in = randomGrid(15, 6, 1906);
    const cg::Grid got = resize(in, 5, 18, cg::Kernel{Filter::Lanczos3}, Border::Mirror);
    ASSERT_EQ(got.width, 5) << "the new width (§19.4)";
    ASSERT_EQ(got.height, 18) << "the new height (§19.4)";
    // Columns of the result by hand: rows shrunk 15 -> 5 (scale 3), then columns enlarged 6 ->
    // 18 (scale 1), by resample1D.
    cg::Grid rows(5, 6);
    for (int y = 0; y < 6; ++y) {
        const Signal row(in.values.begin() + y * 15, in.values.begin() + (y + 1) * 15);
        const Signal r = resample1D(row, 5, cg::Kernel{Filter::Lanczos3}, Border::Mirror);
        for (int x = 0; x < 5; ++x)
            rows.at(x, y) = r[size_t(x)];
    }
    for (int x = 0; x < 5; ++x) {
        Signal col(6);
        for (int y = 0; y < 6; ++y)
            col[size_t(y)] = rows.at(x, y);
        const Signal c = resample1D(col, 18, cg::Kernel{Filter::Lanczos3}, Border::Mirror);
        for (int y = 0; y < 18; ++y)
            ASSERT_NEAR(got.at(x, y), c[size_t(y)], 1e-12)
                << "at (" << x << ", " << y << "): each axis has its own scale (3 along x, 1 "
                << "along y here) and its own weights; rows to the new width, then columns "
                   "(§19.4, §19.6)";
    }
}

// A zone plate of 512 x 512 (1/4 cycle per pixel at its edges) shrunk by 4 to 128 x 128 has 1
// cycle per output pixel at its edges: without the band-limit (the kernel at scale 1) it aliases
// as point sampling does (about 1); widened by 4, mitchell and lanczos3 leave under 0.08 (the
// solution: 0.017 and 0.038, lanczos3's being mostly its transition band just past Nyquist)
// and keep most of the passband (0.87 and 1.03).
TEST(Unit, Task5_ShrinkDoesNotAlias) {
    const cg::Grid input = sampledPlate(inputPlate(128, 4));
    for (Filter f : {Filter::Mitchell, Filter::Lanczos3}) {
        const cg::Grid out = resize(input, 128, 128, cg::Kernel{f}, Border::Clamp);
        const cg::AliasingMeasure a = cg::measureAliasing(out, outputPlate(128));
        EXPECT_LT(a.aliased, 0.08)
            << cg::Kernel{f}.name() << ": aliased energy " << a.aliased
            << " (point sampling is about 1): is the band-limit missing, the kernel not widened "
               "by the shrink factor (Task 19.2)? (§19.3, §19.5.1)";
        EXPECT_GT(a.passband, 0.7) << cg::Kernel{f}.name() << ": passband " << a.passband
                                   << ": the kernel is too wide, blurring what the output can "
                                      "hold (§19.3)";
    }
}

// ---------------------------------------------------------------- Images

TEST(Images, Task3_WeightsTable) {
    cg::testing::expectMatchesReference(
        "weights", cg::toImage(weightsPicture()),
        "lanczos3's weights for 40 -> 15 and 15 -> 40 as a matrix: each row's band should be "
        "centred on (i + 1/2) in / out - 1/2 (Task 19.1), 40/15 times wider when shrinking "
        "(Task 19.2) and sum to 1 (§19.4)");
}

TEST(Images, Task5_Enlarged) {
    cg::testing::expectMatchesReference(
        "enlarged", cg::toImage(enlargedPicture()),
        "the test card enlarged 4 times by box, tent, gaussian, mitchell, lanczos3 (clamped "
        "border): check the pixel centres (Task 19.1) and the scale 1 when enlarging (Task 19.2) "
        "(§19.2)");
}

TEST(Images, Task5_Shrunk) {
    cg::testing::expectMatchesReference(
        "shrunk", cg::toImage(shrunkPicture()),
        "a zone plate shrunk by 4 through each kernel: check the kernel widened by the shrink "
        "factor (Task 19.2) and the normalized weights (Task 19.3) (§19.3, §19.5)");
}
