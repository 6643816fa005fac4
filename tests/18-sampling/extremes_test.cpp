// Lab 18-sampling at the edges (handouts/README.md: filter support wider than the image;
// frequencies exactly at and just past Nyquist; DC preserved by every normalized kernel;
// 1-sample signals), and the refusals of bad arguments (BadInput). Each test names the failure
// it guards against. Expected values are worked in the comments or computed independently
// (cg::borderIndex, FFTW).
#include "support.h"

using namespace samplingtest;

// ---------------------------------------------------------------- Task 18.1

// Guards against: a mirror or wrap that reflects only once (i = -n - 3 read as if it were
// -3 reflected into range, or out of range), and overflow far outside; n = 1, where every
// mode but zero is sample 0.
TEST(Extremes, Task1_FarOutsideAndOneSample) {
    for (Border b : cg::kBorders)
        for (long i : {-1000000000007L, -23L, -8L, 13L, 99L, 1000000000039L})
            for (long n : {1L, 2L, 3L, 7L})
                ASSERT_EQ(extendIndex(i, n, b), cg::borderIndex(i, n, b))
                    << cg::borderName(b) << ", index " << i << " of " << n
                    << ": the modes are defined for every i, however far outside: wrap and "
                       "mirror repeat with periods n and 2n (§18.3)";
}

// ---------------------------------------------------------------- Task 18.2

// Guards against: reading f[k] for k outside 0 ... n - 1 once the kernel is wider than the
// signal (a wrap or mirror that reflects only once, a clamp applied to one side). 3 samples, 15
// taps, every border, against the definition.
TEST(Extremes, Task2_SupportWiderThanTheSignal) {
    const Signal f = {0.25, -1, 2};
    const Taps h = randomTaps(15, 6, 1881);
    for (Border b : cg::kBorders) {
        const double d = largestDifference(convolve(f, h, b), referenceConvolve(f, h, b));
        EXPECT_LE(d, 1e-14) << cg::borderName(b) << ": a kernel of 15 taps on 3 samples reads "
                            << "up to 8 samples past each end; extend every index (§18.3); if "
                               "Unit.Task2_* fail too, fix those first";
    }
}

// Guards against: a 1-sample signal treated as empty, or its border mishandled. With clamp,
// wrap and mirror every index is sample 0, so f * h = f[0] sum(w); with zero only the origin's
// tap meets it.
TEST(Extremes, Task2_OneSample) {
    const Taps h{{0.5, 2, -1, 4}, 1};
    for (Border b : {Border::Clamp, Border::Wrap, Border::Mirror}) {
        const Signal got = convolve({3}, h, b);
        ASSERT_EQ(got.size(), 1u) << cg::borderName(b);
        EXPECT_NEAR(got[0], 3 * 5.5, 1e-14) << cg::borderName(b) << ": one sample is the whole "
                                            << "signal on every side (§18.3)";
    }
    const Signal zero = convolve({3}, h, Border::Zero);
    ASSERT_EQ(zero.size(), 1u);
    EXPECT_EQ(zero[0], 6.0) << "zero border: only the tap at offset 0 meets the one sample";
    EXPECT_TRUE(convolve({}, h, Border::Wrap).empty()) << "an empty signal gives an empty one";
}

// ---------------------------------------------------------------- Task 18.3

// Guards against: a kernel that changes the mean brightness (weights not normalized, or
// normalized by the continuous integral, which for lanczos3 is 0.997 and for the cut gaussian
// 0.9973). A constant 0.7 through every kernel at every scale stays 0.7 with clamp, wrap and
// mirror, to rounding (a sum of up to 301 products: 1e-14); the weights' DFT at frequency 0 (their
// sum) is 1.
TEST(Extremes, Task3_DCPreservedByEveryKernel) {
    const Signal flat(40, 0.7);
    for (cg::Filter f : cg::kFilters)
        for (double scale : {0.25, 1.0, 3.3, 50.0}) {
            const Taps t = discreteKernel(cg::Kernel{f}, scale);
            ASSERT_NEAR(sum(t.weights), 1.0, 1e-14)
                << cg::Kernel{f}.name() << " at scale " << scale
                << ": the weights must sum to 1, whatever the continuous kernel's integral; "
                   "normalize by their own sum (§18.4)";
            for (Border b : {Border::Clamp, Border::Wrap, Border::Mirror}) {
                const Signal out = convolve(flat, t, b);
                for (double v : out)
                    ASSERT_NEAR(v, 0.7, 1e-14)
                        << cg::Kernel{f}.name() << " at scale " << scale << ", "
                        << cg::borderName(b)
                        << " border: a normalized filter keeps a constant signal (DC) as it is "
                           "(§18.4)";
            }
        }
}

// Guards against: scales so small that no tap is left (a kernel of no weights), or so large that
// the count is wrong. Scale 0.01: one tap of weight 1 for every kernel; scale 50 for lanczos3:
// 301 taps.
TEST(Extremes, Task3_TinyAndHugeScales) {
    for (cg::Filter f : cg::kFilters) {
        const Taps t = discreteKernel(cg::Kernel{f}, 0.01);
        ASSERT_EQ(t.weights.size(), 1u)
            << cg::Kernel{f}.name() << " at scale 0.01: only the tap at 0 is in the support";
        EXPECT_EQ(t.weights[0], 1.0);
        EXPECT_EQ(t.origin, 0);
    }
    const Taps wide = discreteKernel(cg::Kernel{cg::Filter::Lanczos3}, 50);
    EXPECT_EQ(wide.weights.size(), 301u) << "|j| <= floor(3 x 50)";
    EXPECT_EQ(wide.origin, 150);
}

// ---------------------------------------------------------------- Task 18.4

// Guards against: a 2D filter that reads outside a tiny image when the kernel is wider than it
// (9 x 9 taps on 3 x 2 samples), on either axis, at every border. Separable and direct, against
// the definition.
TEST(Extremes, Task4_KernelWiderThanTheImage) {
    const cg::Grid image = randomGrid(3, 2, 1891);
    const Taps t = discreteKernel(cg::Kernel{cg::Filter::Gaussian}, 3);
    ASSERT_EQ(t.weights.size(), 9u);
    for (Border b : cg::kBorders) {
        const cg::Grid want = referenceConvolve2D(image, outerProduct(t, t), 4, 4, b);
        EXPECT_LE(largestDifference(filterSeparable(image, t, t, b), want), 1e-14)
            << cg::borderName(b) << ", separable: 9 taps on 3 x 2 samples (§18.3, §18.5)";
        EXPECT_LE(largestDifference(convolve2D(image, outerProduct(t, t), 4, 4, b), want), 1e-14)
            << cg::borderName(b) << ", direct: 9 x 9 taps on 3 x 2 samples (§18.3)";
    }
    const cg::Grid one = filterSeparable(cg::Grid(1, 1, 0.4), t, t, Border::Mirror);
    EXPECT_NEAR(one.at(0, 0), 0.4, 1e-15) << "a 1 x 1 image stays as it is when mirrored";
}

// ---------------------------------------------------------------- Task 18.5

// Guards against: a DFT that needs two samples (an off-by-one in the loops) or divides by n - 1.
TEST(Extremes, Task5_OneSample) {
    const Spectrum x = {Complex(0.3, -2)};
    EXPECT_EQ(dft(x), x) << "the DFT of one sample is that sample (§18.10)";
    EXPECT_EQ(inverseDft(x), x) << "and so is its inverse (§18.16)";
}

// Guards against: losing the Nyquist frequency, or spreading it. cos(pi j) = (-1)^j, the
// highest frequency n samples hold, is all in bin n/2: X[n/2] = n, every other bin 0 (1e-12).
TEST(Extremes, Task5_ExactlyAtNyquist) {
    const int n = 64;
    Spectrum x(static_cast<size_t>(n));
    for (int j = 0; j < n; ++j)
        x[size_t(j)] = j % 2 ? -1.0 : 1.0;
    const Spectrum X = dft(x);
    for (int k = 0; k < n; ++k)
        ASSERT_LE(std::abs(X[size_t(k)] - Complex(k == n / 2 ? n : 0, 0)), 1e-12)
            << "bin " << k << ": (-1)^j is the Nyquist frequency, all in bin n/2 (§18.11.1)";
}

// Guards against: believing a frequency past Nyquist survives sampling. cos(2 pi (n/2 + 3) j / n)
// has the same samples as cos(2 pi (n/2 - 3) j / n): its spectrum is the alias's, bins n/2 - 3 and
// n/2 + 3 (= -(n/2 - 3)), n/2 each: the DFT cannot tell them apart (§18.20).
TEST(Extremes, Task5_JustPastNyquistAliases) {
    const int n = 64;
    Spectrum past(static_cast<size_t>(n)), alias(static_cast<size_t>(n));
    for (int j = 0; j < n; ++j) {
        past[size_t(j)] = std::cos(2 * kPi * (n / 2 + 3) * j / n);
        alias[size_t(j)] = std::cos(2 * kPi * (n / 2 - 3) * j / n);
    }
    const Spectrum X = dft(past);
    EXPECT_LE(largestDifference(X, fftwForward(alias)), 1e-11)
        << "the spectrum of a cosine 3 bins past Nyquist is its alias's, 3 bins below (§18.20)";
    EXPECT_NEAR(std::abs(X[size_t(n / 2 - 3)]), n / 2.0, 1e-11);
}

// Guards against: twiddle angles computed as 2 pi j k / n with j k up to n^2, whose cosine and
// sine carry an error of about j k / n ulps of 2 pi. At n = 4096 against FFTW within 1e-11: j k
// reduced mod n first, 6.6e-13 (measured); the plain angle, 1.6e-10.
TEST(Extremes, Task5_LargeTransform) {
    const int n = 4096;
    const Spectrum x = randomComplex(n, 1899);
    const double d = largestDifference(dft(x), fftwForward(x));
    EXPECT_LE(d, 1e-11) << "n = 4096: off FFTW by " << d
                        << "; reduce j k mod n before forming the angle 2 pi (j k mod n) / n, so "
                           "that cos and sin see an angle below 2 pi (§18.10)";
}

// ---------------------------------------------------------------- Task 18.6

// Guards against: believing sampling keeps everything at Nyquist. sin(pi x) is 0 at every
// sample: it is lost, and the band-limited signal through the samples is 0 everywhere;
// cos(pi x), sampled as (-1)^j, comes back as cos(pi x), the Nyquist term (1e-12).
TEST(Extremes, Task6_ExactlyAtNyquist) {
    const int n = 16;
    Signal sine(static_cast<size_t>(n)), cosine(static_cast<size_t>(n));
    for (int j = 0; j < n; ++j) {
        sine[size_t(j)] = std::sin(kPi * j);
        cosine[size_t(j)] = std::cos(kPi * j);
    }
    const std::vector<double> xs = {0.5, 1.25, 6.7};
    const Signal s = bandLimitedInterpolate(sine, xs), c = bandLimitedInterpolate(cosine, xs);
    for (size_t i = 0; i < xs.size(); ++i) {
        EXPECT_NEAR(s[i], 0.0, 1e-12) << "sin(pi x) has samples 0: nothing to reconstruct";
        EXPECT_NEAR(c[i], std::cos(kPi * xs[i]), 1e-12)
            << "at x = " << xs[i] << ": the Nyquist bin is X[n/2] cos(pi x), half at +n/2 and "
            << "half at -n/2 (§18.11.1)";
    }
}

// Guards against: expecting a frequency past Nyquist back. A cosine 2 bins past Nyquist (n/2 + 2
// cycles in n samples) reconstructs as its alias, n/2 - 2 cycles (1e-12).
TEST(Extremes, Task6_JustPastNyquistComesBackAsItsAlias) {
    const int n = 20;
    Signal s(static_cast<size_t>(n));
    for (int j = 0; j < n; ++j)
        s[size_t(j)] = std::cos(2 * kPi * (n / 2 + 2) * j / n);
    const std::vector<double> xs = {0.3, 4.5, 11.1};
    const Signal got = bandLimitedInterpolate(s, xs);
    for (size_t i = 0; i < xs.size(); ++i)
        EXPECT_NEAR(got[i], std::cos(2 * kPi * (n / 2 - 2) * xs[i] / n), 1e-12)
            << "the samples are the alias's, so the band-limited signal is the alias (§18.20)";
}

// Guards against: one sample treated as none, and a kernel wider than the signal reading past
// it. One sample: the band-limited signal is that constant; a lanczos3 reconstruction of 2
// samples, wrapped, equals the sum over the periodic extension (computed here by
// cg::borderIndex).
TEST(Extremes, Task6_OneSampleAndWideKernel) {
    const Signal one = bandLimitedInterpolate({2.5}, {0.0, 0.4, -7.2});
    ASSERT_EQ(one.size(), 3u);
    for (double v : one)
        EXPECT_NEAR(v, 2.5, 1e-15) << "one sample: the constant (§18.11.1)";
    const Signal two = {1.0, -0.5};
    const cg::Kernel lanczos{cg::Filter::Lanczos3};
    for (double x : {0.2, 0.5, 1.7}) {
        double want = 0;
        for (long i = -3; i <= 5; ++i)
            want += cg::sampleAt(two, i, Border::Wrap) * lanczos(x - double(i));
        EXPECT_NEAR(reconstruct(two, lanczos, Border::Wrap, x), want, 1e-14)
            << "lanczos3 reaches 3 samples each way: past both ends of a 2-sample signal";
    }
}

// ---------------------------------------------------------------- Task 18.7

// Guards against: off-by-one margins at a 1 x 1 picture with a wide filter (lanczos3 at scale 2,
// m = 3: a fine grid of 3 + 2 x 18 samples a side). A constant scene stays that constant
// (normalized weights), and a scene linear in x keeps its value at the centre, 0.5 (the filter is
// symmetric): 1e-13.
TEST(Extremes, Task7_OnePixelWideFilter) {
    const cg::Kernel k{cg::Filter::Lanczos3};
    const cg::Grid flat = prefilterAndSample([](double, double) { return 0.3; }, 1, 1, k, 2, 3);
    ASSERT_EQ(flat.width, 1);
    EXPECT_NEAR(flat.at(0, 0), 0.3, 1e-13) << "a constant scene through a normalized filter";
    const cg::Grid ramp = prefilterAndSample([](double x, double) { return x; }, 1, 1, k, 2, 3);
    EXPECT_NEAR(ramp.at(0, 0), 0.5, 1e-13)
        << "x through a symmetric filter centred on the pixel's centre (1/2, 1/2) is 1/2; the "
           "fine grid must reach past the picture's edges by the filter's radius (§18.8)";
}

// ---------------------------------------------------------------- bad input

// Guards against: a filter with no taps, or an origin outside them, read out of bounds.
TEST(BadInput, Task2_NoTapsOrOriginOutside) {
    using cg::testing::expectRefused;
    expectRefused(
        [] {
            convolve({1, 2}, Taps{{}, 0}, Border::Zero);
        },
        "taps", "a filter with no taps");
    expectRefused(
        [] {
            convolve({1, 2}, Taps{{1, 2}, 2}, Border::Zero);
        },
        "origin", "origin 2 of 2 taps");
    expectRefused([] { convolve({1, 2}, Taps{{1, 2}, -1}, Border::Zero); }, "origin", "origin -1");
}

// Guards against: NaN or infinite weights from a scale that is 0, negative or not a number.
TEST(BadInput, Task3_ScaleNotPositive) {
    using cg::testing::expectRefused;
    for (double s : {0.0, -1.0, std::nan(""), double(INFINITY)})
        expectRefused([&] { discreteKernel(cg::Kernel{cg::Filter::Tent}, s); }, "scale",
                      "scale " + std::to_string(s));
    expectRefused([] { extendIndex(0, 0, Border::Clamp); }, "a signal of 0 samples");
}

TEST(BadInput, Task4_BadKernels) {
    using cg::testing::expectRefused;
    const cg::Grid image(4, 4, 1.0);
    expectRefused([&] { convolve2D(image, cg::Grid(0, 3), 0, 0, Border::Zero); },
                  "an empty 2D kernel");
    expectRefused([&] { convolve2D(image, cg::Grid(2, 2), 2, 0, Border::Zero); }, "origin",
                  "an origin outside the 2D kernel");
    expectRefused(
        [&] {
            filterSeparable(image, Taps{{}, 0}, Taps{{1}, 0}, Border::Zero);
        },
        "an empty horizontal filter");
    expectRefused(
        [&] {
            filterSeparable(image, Taps{{1}, 0}, Taps{{1}, 3}, Border::Zero);
        },
        "a vertical origin outside its taps");
}

TEST(BadInput, Task5_EmptySignal) {
    using cg::testing::expectRefused;
    expectRefused([] { dft({}); }, "the DFT of no samples");
    expectRefused([] { inverseDft({}); }, "the inverse DFT of no coefficients");
}

TEST(BadInput, Task6_NoSamplesOrBadX) {
    using cg::testing::expectRefused;
    const cg::Kernel tent{cg::Filter::Tent};
    expectRefused([&] { reconstruct({}, tent, Border::Clamp, 0.5); }, "no samples");
    expectRefused([&] { reconstruct({1, 2}, tent, Border::Clamp, std::nan("")); }, "x NaN");
    expectRefused([&] { reconstruct({1, 2}, tent, Border::Clamp, INFINITY); }, "x infinite");
    expectRefused([] { bandLimitedInterpolate({}, {0.5}); }, "no samples");
    expectRefused([] { bandLimitedInterpolate({1, 2}, {std::nan("")}); }, "x NaN");
}

TEST(BadInput, Task7_BadSizesAndSupersamples) {
    using cg::testing::expectRefused;
    const Scene s = [](double, double) { return 0.0; };
    const cg::Kernel box{cg::Filter::Box};
    expectRefused([&] { prefilterAndSample(s, 0, 4, box, 1, 1); }, "width 0");
    expectRefused([&] { prefilterAndSample(s, 4, -1, box, 1, 1); }, "height -1");
    expectRefused([&] { prefilterAndSample(s, 4, 4, box, 1, 4); }, "supersamples",
                  "even supersamples: no fine sample at the pixel centre");
    expectRefused([&] { prefilterAndSample(s, 4, 4, box, 1, 0); }, "supersamples", "0");
    expectRefused([&] { prefilterAndSample(s, 4, 4, box, 1, 17); }, "supersamples", "17");
    expectRefused([&] { prefilterAndSample(s, 4, 4, box, 0, 3); }, "scale 0");
}
