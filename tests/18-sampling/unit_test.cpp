// Lab 18-sampling: Unit tests (worked values; the border modes against the framework's
// cg::borderIndex; convolution against its definition and, through the convolution theorem,
// against FFTW; the DFT against FFTW) and Images (the pictures against the references made by
// the solution). Extremes and bad input are in extremes_test.cpp. Test names carry the task id
// (Task5_ = Task 18.5). Every expected value is derived in a comment or computed independently.
#include "support.h"

#include "pictures.h"

using namespace samplingtest;

// ---------------------------------------------------------------- Task 18.1

// n = 5, by hand: zero gives -1 outside; clamp the nearest end; wrap i mod 5 (-1 -> 4, -6 -> 4,
// 7 -> 2); mirror the period 0 1 2 3 4 4 3 2 1 0 (-1 -> 0, -2 -> 1, 5 -> 4, 6 -> 3, 10 -> 0).
TEST(Unit, Task1_WorkedIndices) {
    const char* hint = "border modes (§18.3): zero -1, clamp the nearest end, wrap i mod n, "
                       "mirror the signal reflected with its edge sample repeated";
    EXPECT_EQ(extendIndex(3, 5, Border::Zero), 3) << hint;
    EXPECT_EQ(extendIndex(-1, 5, Border::Zero), -1) << hint;
    EXPECT_EQ(extendIndex(5, 5, Border::Zero), -1) << hint;
    EXPECT_EQ(extendIndex(-3, 5, Border::Clamp), 0) << hint;
    EXPECT_EQ(extendIndex(9, 5, Border::Clamp), 4) << hint;
    EXPECT_EQ(extendIndex(7, 5, Border::Wrap), 2) << hint;
    EXPECT_EQ(extendIndex(-1, 5, Border::Mirror), 0)
        << "mirror repeats the edge sample: ... 1 0 | 0 1 2 ..., so -1 is sample 0 (reflecting "
           "about sample 0 itself, -1 -> 1, is another convention, not this kit's). "
        << hint;
    EXPECT_EQ(extendIndex(-2, 5, Border::Mirror), 1) << hint;
    EXPECT_EQ(extendIndex(5, 5, Border::Mirror), 4) << hint;
    EXPECT_EQ(extendIndex(6, 5, Border::Mirror), 3) << hint;
    EXPECT_EQ(extendIndex(10, 5, Border::Mirror), 0) << hint;
}

// Wrap on the negative side, where C++'s % truncates toward zero: -1 % 5 is -1, not 4.
TEST(Unit, Task1_WrapNegativeIndices) {
    for (long i = -12; i < 0; ++i) {
        const long got = extendIndex(i, 5, Border::Wrap), want = ((i % 5) + 5) % 5;
        EXPECT_EQ(got, want) << "wrap of " << i << " in 5 samples: "
                             << (got == i % 5 ? "that is i % n, which C++ truncates toward zero "
                                                "for a negative i: add n when the remainder is "
                                                "negative (§18.3)"
                                              : "i mod n, in 0 ... n - 1 (§18.3)");
        if (HasFailure()) return;
    }
}

// Every mode against the framework's cg::borderIndex (OpenImageIO's wrap modes) for n = 1 ... 9,
// i = -40 ... 40.
TEST(Unit, Task1_MatchesTheFramework) {
    for (Border b : cg::kBorders)
        for (long n = 1; n <= 9; ++n)
            for (long i = -40; i <= 40; ++i) {
                ASSERT_EQ(extendIndex(i, n, b), cg::borderIndex(i, n, b))
                    << cg::borderName(b) << ", index " << i << " of " << n
                    << " samples, not as OpenImageIO's wrap modes index it (cg/signal.h defines "
                    << "each mode; §18.3)";
            }
}

// ---------------------------------------------------------------- Task 18.2

// f = 1 2 3 4 5, h = (1, 2, 3) with origin 1 (offsets -1, 0, +1), zero border:
// (f * h)[i] = 1 f[i + 1] + 2 f[i] + 3 f[i - 1]: 2+2 = 4, 3+4+3 = 10, 4+6+6 = 16, 22, 10+12 = 22.
TEST(Unit, Task2_WorkedValues) {
    const Signal got = convolve({1, 2, 3, 4, 5}, Taps{{1, 2, 3}, 1}, Border::Zero);
    const Signal want = {4, 10, 16, 22, 22};
    std::string why = "(f * h)[i] = sum_j w[j] f[i - (j - origin)], zero outside (§18.3)";
    if (got == Signal{8, 14, 20, 26, 14})
        why = "that is the correlation sum_j w[j] f[i + (j - origin)]: convolution flips the "
              "kernel (§18.3)";
    EXPECT_EQ(got, want) << "got " << show(got) << ". " << why;
}

// The one-weight kernels: the identity (weight 1 at offset 0), and a weight 1 at offset +1,
// which moves the signal one sample right: (f * h)[i] = f[i - 1]. Correlation moves it left.
TEST(Unit, Task2_AsymmetricKernelShiftsRight) {
    const Signal f = {5, 1, 4, 2, 3};
    EXPECT_EQ(convolve(f, Taps{{1}, 0}, Border::Zero), f)
        << "one weight 1 at offset 0 leaves the signal as it is (§18.4)";
    const Signal got = convolve(f, Taps{{0, 0, 1}, 1}, Border::Wrap);
    const Signal want = {3, 5, 1, 4, 2};
    EXPECT_EQ(got, want) << "the kernel with weight 1 at offset +1, wrapped, got " << show(got)
                         << (got == Signal{1, 4, 2, 3, 5}
                                 ? ": that moved the signal left, f[i + 1]: correlation, not "
                                   "convolution; the sum runs over f[i - offset] (§18.3)"
                                 : ": (f * h)[i] = f[i - 1] (§18.3)");
}

// Random signals and kernels of every shape (odd, even, origin at either end) against the
// definition, each border (the reference sums the same terms in the same order: exact to
// rounding, 1e-14).
TEST(Unit, Task2_MatchesTheDefinition) {
    for (Border b : cg::kBorders)
        for (auto [n, taps, origin] : {std::tuple{20, 5, 2}, std::tuple{17, 4, 0},
                                       std::tuple{9, 6, 5}, std::tuple{30, 1, 0}}) {
            const Signal f = randomSignal(n, 1800 + n);
            const Taps h = randomTaps(taps, origin, 1900 + taps);
            size_t at = 0;
            const double d = largestDifference(convolve(f, h, b), referenceConvolve(f, h, b), &at);
            EXPECT_LE(d, 1e-14) << cg::borderName(b) << ", " << n << " samples, " << taps
                                << " taps with origin " << origin << ": off by " << d
                                << " at sample " << at
                                << "; check the index i - (j - origin) and the border (§18.3)";
        }
}

// The convolution theorem (§18.17): with the wrap border, convolution is circular, and its DFT
// is the product of the DFTs. Held against FFTW: the kernel laid out on a circle of n samples
// (offset d at index d mod n), then FFTW's inverse of the product. Tolerance 1e-12 (the FFT's
// own rounding is about 1e-15 here).
TEST(Unit, Task2_WrapIsCircularConvolution) {
    const int n = 48;
    const Signal f = randomSignal(n, 1811);
    const Taps h = randomTaps(7, 2, 1812);
    Spectrum F(f.begin(), f.end()), H(size_t(n), 0.0);
    for (size_t j = 0; j < h.weights.size(); ++j)
        H[size_t((long(j) - h.origin + n) % n)] += h.weights[j];
    const Spectrum Ff = fftwForward(F), Hf = fftwForward(H);
    Spectrum product(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k)
        product[size_t(k)] = Ff[size_t(k)] * Hf[size_t(k)];
    const Spectrum want = fftwInverse(product);
    const Signal got = convolve(f, h, Border::Wrap);
    double worst = 0;
    for (int i = 0; i < n; ++i)
        worst = std::max(worst, std::abs(got[size_t(i)] - want[size_t(i)]));
    EXPECT_LE(worst, 1e-12) << "wrap-border convolution should be FFTW's circular convolution: "
                               "the inverse DFT of the product of the DFTs (§18.17)";
}

// ---------------------------------------------------------------- Task 18.3

// By hand: box at scale 1 is one tap (box(+-1) = 0); at scale 2 the taps at +-1 sit on the box's
// edge, box(+-1/2) = 1/2: (1/2, 1, 1/2) / 2; at scale 3, three equal taps. Tent at scale 2: (0,
// 1/2, 1, 1/2, 0) / 2. Gaussian at scale 1: taps at 0, +-1 of exp(0), exp(-2): normalized
// (e^-2, 1, e^-2) / (1 + 2 e^-2).
TEST(Unit, Task3_WorkedTaps) {
    const auto expectTaps = [](const Taps& got, const std::vector<double>& want, int origin,
                               const std::string& what) {
        ASSERT_EQ(got.weights.size(), want.size())
            << what << ": taps at every j with |j| <= floor(radius * scale) (§18.4)";
        EXPECT_EQ(got.origin, origin) << what << ": the origin is the tap at j = 0";
        for (size_t j = 0; j < want.size(); ++j)
            EXPECT_NEAR(got.weights[j], want[j], 1e-15)
                << what << ", tap " << j << " (sum of the weights: " << sum(got.weights)
                << "; they should be kernel(j / scale) over their sum) (§18.4)";
    };
    expectTaps(discreteKernel(cg::Kernel{cg::Filter::Box}, 1), {1}, 0, "box at scale 1");
    expectTaps(discreteKernel(cg::Kernel{cg::Filter::Box}, 2), {0.25, 0.5, 0.25}, 1,
               "box at scale 2");
    expectTaps(discreteKernel(cg::Kernel{cg::Filter::Box}, 3), {1.0 / 3, 1.0 / 3, 1.0 / 3}, 1,
               "box at scale 3");
    expectTaps(discreteKernel(cg::Kernel{cg::Filter::Tent}, 2), {0, 0.25, 0.5, 0.25, 0}, 2,
               "tent at scale 2");
    const double e = std::exp(-2.0), s = 1 + 2 * e;
    expectTaps(discreteKernel(cg::Kernel{cg::Filter::Gaussian}, 1), {e / s, 1 / s, e / s}, 1,
               "gaussian at scale 1");
}

// Normalized: the weights of every kernel at every scale sum to 1, to rounding (1e-14), and are
// proportional to kernel(j / scale).
TEST(Unit, Task3_WeightsSumToOne) {
    for (cg::Filter f : cg::kFilters)
        for (double scale : {0.7, 1.0, 1.5, 2.5, 4.0}) {
            const cg::Kernel k{f};
            const Taps t = discreteKernel(k, scale);
            const double total = sum(t.weights);
            ASSERT_NEAR(total, 1.0, 1e-14)
                << k.name() << " at scale " << scale << ": the weights sum to " << total
                << (std::fabs(total - 1) > 1e-6 ? "; the weights are not normalized: divide "
                                                  "each by their sum, so that a constant signal "
                                                  "stays constant (§18.4)"
                                                : "")
                << " (§18.4)";
            const int r = int(std::floor(k.radius() * scale));
            ASSERT_EQ(t.weights.size(), size_t(2 * r + 1)) << k.name() << " at " << scale;
            double S = 0;
            for (int j = -r; j <= r; ++j)
                S += k(j / scale);
            for (int j = -r; j <= r; ++j)
                EXPECT_NEAR(t.weights[size_t(j + r)], k(j / scale) / S, 1e-15)
                    << k.name() << " at scale " << scale << ", tap " << j
                    << ": each weight is kernel(j / scale) over the sum of them all (§18.4)";
        }
}

// ---------------------------------------------------------------- Task 18.4

// A 3 x 2 image and a 2 x 2 kernel with origin (0, 0), zero border, by hand:
// out(x, y) = sum k(u, v) in(x - u, y - v). in = [1 2 3; 4 5 6], k = [1 10; 100 1000]:
// out(0,0) = 1; out(1,0) = 2 + 10; out(2,0) = 3 + 20; out(0,1) = 4 + 100;
// out(1,1) = 5 + 40 + 200 + 1000 = 1245; out(2,1) = 6 + 50 + 300 + 2000 = 2356.
TEST(Unit, Task4_DirectWorkedValues) {
    cg::Grid in(3, 2), k(2, 2);
    in.values = {1, 2, 3, 4, 5, 6};
    k.values = {1, 10, 100, 1000};
    const cg::Grid got = convolve2D(in, k, 0, 0, Border::Zero);
    ASSERT_EQ(got.width, 3);
    ASSERT_EQ(got.height, 2);
    const std::vector<double> want = {1, 12, 23, 104, 1245, 2356};
    EXPECT_EQ(got.values, want) << "got " << show(got.values)
                                << ": out(x, y) = sum k(u, v) image(x - (u - ox), y - (v - oy)); "
                                   "u runs along x, v along y (§18.3)";
}

// The direct sum against the definition, random images and kernels, each border.
TEST(Unit, Task4_DirectMatchesTheDefinition) {
    for (Border b : cg::kBorders) {
        const cg::Grid image = randomGrid(9, 7, 1841), kernel = randomGrid(4, 3, 1842);
        const double d = largestDifference(convolve2D(image, kernel, 1, 2, b),
                                           referenceConvolve2D(image, kernel, 1, 2, b));
        EXPECT_LE(d, 1e-13) << cg::borderName(b) << ": off by " << d
                            << "; the image is extended on each axis by the border (§18.3)";
    }
}

// Separable equals direct for the outer product of the taps, at every border (rows then columns
// adds the same products in another order: 1e-13).
TEST(Unit, Task4_SeparableMatchesDirect) {
    for (Border b : cg::kBorders) {
        const cg::Grid image = randomGrid(11, 8, 1843);
        const Taps h = randomTaps(5, 1, 1844), v = randomTaps(3, 2, 1845);
        const cg::Grid want = referenceConvolve2D(image, outerProduct(h, v), 1, 2, b);
        const cg::Grid got = filterSeparable(image, h, v, b);
        const double d = largestDifference(got, want);
        std::string why = "rows with `horizontal`, then columns with `vertical` (§18.5)";
        if (largestDifference(got, referenceConvolve2D(image, outerProduct(v, h), 2, 1, b)) < 1e-9)
            why = "that is the kernel turned by 90 degrees: horizontal goes along the rows (x), "
                  "vertical down the columns (y) (§18.5)";
        EXPECT_LE(d, 1e-13) << cg::borderName(b) << ": off by " << d << "; " << why;
    }
}

// ---------------------------------------------------------------- Task 18.5

// Against FFTW's forward transform (unscaled, e^-) on random complex signals of sizes prime,
// even, odd and a power of 2. The tolerance, 2e-13 n for entries of size 1, admits the plain
// angle 2 pi j k / n (measured: 1.9e-12 at n = 256) as well as the reduced one (2.3e-14); a
// wrong sign or scale is off by about 1.
TEST(Unit, Task5_MatchesFFTW) {
    for (int n : {2, 3, 5, 8, 12, 31, 64, 100, 256}) {
        const Spectrum x = randomComplex(n, 1850 + n);
        const Spectrum got = dft(x), want = fftwForward(x);
        ASSERT_EQ(got.size(), want.size()) << "n = " << n;
        size_t at = 0;
        const double d = largestDifference(got, want, &at), tol = 2e-13 * n;
        if (d <= tol) continue;
        Spectrum conj(want.size()), scaled(want.size());
        for (size_t k = 0; k < want.size(); ++k)
            conj[k] = fftwInverse(x)[k] * double(n), scaled[k] = want[k] / double(n);
        std::string why = "X[k] = sum_j x[j] e^(-2 pi i j k / n), unscaled (§18.10-18.11)";
        if (largestDifference(got, conj) <= 1e-9)
            why = "that is the transform with e^(+2 pi i j k / n): the sign of the exponent is "
                  "wrong; the forward DFT has the minus (§18.10)";
        else if (largestDifference(got, scaled) <= 1e-9)
            why = "that is FFTW's transform scaled by 1/n: the forward DFT is unscaled in this "
                  "kit (FFTW's convention); the 1/n belongs to the inverse (§18.16)";
        FAIL() << "n = " << n << ": bin " << at << " is " << got[at] << ", FFTW says " << want[at]
               << " (difference " << d << ", tolerance " << tol << "); " << why;
    }
}

// The inverse against FFTW's backward transform divided by n, and the round trip (tolerance as
// above).
TEST(Unit, Task5_InverseMatchesFFTW) {
    for (int n : {3, 16, 45}) {
        const Spectrum X = randomComplex(n, 1860 + n);
        const double d = largestDifference(inverseDft(X), fftwInverse(X));
        EXPECT_LE(d, 2e-13 * n) << "n = " << n
                                << ": x[j] = (1/n) sum_k X[k] e^(+2 pi i j k / n) (§18.16)";
        const Spectrum x = randomComplex(n, 1870 + n);
        EXPECT_LE(largestDifference(inverseDft(dft(x)), x), 2e-13 * n)
            << "n = " << n << ": the inverse of the DFT gives the signal back (§18.16)";
    }
}

// The box's transform is a sinc (§18.13.2). A box of w = 9 ones centred on sample 0 of n = 288
// (wrapped) has the DFT D(k) = sin(pi k w / n) / sin(pi k / n), real, exactly (the geometric
// series), with zeros at the multiples of n / w = 32. Near k = 0 it is w sinc(k w / n), the
// continuous box's transform: D(k) / (w sinc(kw/n)) = (pi k / n) / sin(pi k / n), within
// 1.03 (pi k / n)^2 / 6 of 1 for k <= 36 (x / sin x = 1 + x^2 / 6 + 7 x^4 / 360 + ...): 2.7%.
TEST(Unit, Task5_BoxTransformIsASinc) {
    const int n = 288, w = 9;
    Spectrum box(size_t(n), 0.0);
    for (int j = -4; j <= 4; ++j)
        box[size_t((j + n) % n)] = 1.0;
    const Spectrum X = dft(box);
    ASSERT_EQ(X.size(), size_t(n));
    EXPECT_NEAR(X[0].real(), 9.0, 1e-12) << "X[0] is the sum of the samples (§18.13.2)";
    for (int k = 1; k < n; ++k) {
        const double dirichlet = std::sin(kPi * k * w / n) / std::sin(kPi * k / n);
        ASSERT_NEAR(X[size_t(k)].real(), dirichlet, 1e-11)
            << "bin " << k << ": a centred box has a real transform, the periodic sinc (§18.13.2)";
        ASSERT_NEAR(X[size_t(k)].imag(), 0.0, 1e-11) << "bin " << k << ": a centred box is even";
        if (k % 32 == 0) {
            ASSERT_NEAR(std::abs(X[size_t(k)]), 0.0, 1e-11) << "a zero of the sinc";
        }
        if (k <= 36) {
            const double x = double(k) * w / n, sinc = w * std::sin(kPi * x) / (kPi * x);
            ASSERT_LE(std::fabs(X[size_t(k)].real() - sinc),
                      std::fabs(sinc) * std::pow(kPi * k / n, 2) / 6 * 1.03 + 1e-12)
                << "bin " << k << ": near 0 the box's DFT is w sinc(k w / n) (§18.13.2)";
        }
    }
}

// ---------------------------------------------------------------- Task 18.6

// The tent reconstructs by linear interpolation; the box by the nearest sample (and the mean of
// the two at a half-way point, where the box is 1/2 on each side).
TEST(Unit, Task6_TentAndBox) {
    const Signal s = {2, 6, -1, 3};
    const cg::Kernel tent{cg::Filter::Tent}, box{cg::Filter::Box};
    EXPECT_NEAR(reconstruct(s, tent, Border::Clamp, 1.25), 6 * 0.75 + (-1) * 0.25, 1e-15)
        << "the tent between samples 1 and 2 is linear interpolation (§18.6)";
    EXPECT_NEAR(reconstruct(s, tent, Border::Clamp, 2.0), -1.0, 1e-15)
        << "at a sample, the tent reconstructs the sample (§18.6)";
    EXPECT_NEAR(reconstruct(s, box, Border::Clamp, 0.7), 6.0, 1e-15)
        << "the box reconstructs the nearest sample (§18.6)";
    EXPECT_NEAR(reconstruct(s, box, Border::Clamp, 2.5), 1.0, 1e-15)
        << "half-way, the box is 1/2 on each side: the mean of the two (§18.6)";
    EXPECT_NEAR(reconstruct(s, tent, Border::Wrap, 3.5), 2.5, 1e-15)
        << "past the last sample the border mode supplies sample 4 = sample 0 when wrapped";
}

// Lanczos-3 reconstructs a slow sinusoid (f = 0.05 cycles per sample) between its samples within
// 8e-3 (measured: 6.1e-3: its weights at a point between samples do not quite sum to 1); the tent
// within 1.3e-2 (linear interpolation's error on a cosine, (2 pi f)^2 / 8 = 1.23e-2): the wider
// kernel is nearer the ideal reconstruction, the sinc.
TEST(Unit, Task6_LanczosBeatsTheTent) {
    const int n = 200;
    Signal s(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i)
        s[size_t(i)] = std::cos(2 * kPi * 0.05 * i);
    double lanczos = 0, tent = 0;
    for (double x = 50; x < 150; x += 0.37) {
        const double want = std::cos(2 * kPi * 0.05 * x);
        lanczos = std::max(
            lanczos,
            std::fabs(reconstruct(s, cg::Kernel{cg::Filter::Lanczos3}, Border::Clamp, x) - want));
        tent = std::max(
            tent, std::fabs(reconstruct(s, cg::Kernel{cg::Filter::Tent}, Border::Clamp, x) - want));
    }
    EXPECT_LE(lanczos, 8e-3) << "lanczos3 should reconstruct a slow cosine closely: the samples "
                                "within 3 of x, each times lanczos3(x - i) (§18.19)";
    EXPECT_LE(tent, 1.3e-2) << "the tent: linear interpolation (§18.6)";
    EXPECT_LT(lanczos, tent / 1.5) << "lanczos3 should beat the tent (§18.19)";
}

// A band-limited periodic signal is its samples' trigonometric interpolant, exactly (§18.11.1):
// 0.5 + 0.3 cos(2 pi 3 x / 32) + 0.2 sin(2 pi 10 x / 32) - 0.1 sin(2 pi 15 x / 32) from 32
// samples, at points between them, within 1e-12.
TEST(Unit, Task6_BandLimitedIsExact) {
    const int n = 32;
    const auto f = [&](double x) {
        return 0.5 + 0.3 * std::cos(2 * kPi * 3 * x / n) + 0.2 * std::sin(2 * kPi * 10 * x / n) -
               0.1 * std::sin(2 * kPi * 15 * x / n);
    };
    Signal s(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i)
        s[size_t(i)] = f(i);
    const std::vector<double> xs = {0.5, 3.25, 7.9, 16.01, 31.5, -2.3};
    const Signal got = bandLimitedInterpolate(s, xs);
    ASSERT_EQ(got.size(), xs.size());
    for (size_t i = 0; i < xs.size(); ++i) {
        std::string why = "the sum of the DFT's waves, bin k at frequency k (k < n/2) or k - n "
                          "(k > n/2), over n (§18.11.1)";
        EXPECT_NEAR(got[i], f(xs[i]), 1e-12)
            << "at x = " << xs[i] << ": " << why
            << "; a bin above n/2 taken at frequency k instead of k - n gives a wave that agrees "
               "at the samples and not between them";
    }
}

// ---------------------------------------------------------------- Task 18.7

// m = 1 and the box at scale 1: one tap, so the picture is the scene at the pixel centres.
TEST(Unit, Task7_PointSampling) {
    const Scene scene = [](double x, double y) { return x * 10 + y * y; };
    const cg::Grid g = prefilterAndSample(scene, 4, 3, cg::Kernel{cg::Filter::Box}, 1, 1);
    ASSERT_EQ(g.width, 4);
    ASSERT_EQ(g.height, 3);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 4; ++x)
            EXPECT_NEAR(g.at(x, y), scene(x + 0.5, y + 0.5), 1e-13)
                << "pixel (" << x << ", " << y << ") is the scene at its centre (x + 1/2, y + 1/2)";
}

// The box at scale 1 with m = 3 is the mean of the 3 x 3 subsamples of the pixel, at offsets
// -1/3, 0, 1/3 from its centre. For f = x^2 that mean is c^2 + (2/3) (1/9) = c^2 + 2/27, c the
// centre's x (the mean of d^2 over -1/3, 0, 1/3 is 2/27).
TEST(Unit, Task7_BoxAveragesThePixel) {
    const cg::Grid g = prefilterAndSample([](double x, double) { return x * x; }, 3, 2,
                                          cg::Kernel{cg::Filter::Box}, 1, 3);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x)
            EXPECT_NEAR(g.at(x, y), (x + 0.5) * (x + 0.5) + 2.0 / 27, 1e-13)
                << "pixel (" << x << ", " << y
                << "): the box at scale 1 through 3 x 3 supersamples is their mean; the fine "
                   "samples are at ((i + 1/2) / m, (j + 1/2) / m) (§18.8)";
}

// The zone plate of the headline picture: with no prefilter it aliases fully (the measure is
// about 1: measured 0.9987); through the gaussian at scale 1 and 5 x 5 supersamples it falls
// below 0.05 (measured 0.0080) while the passband keeps more than half its energy (measured 0.76).
TEST(Unit, Task7_PrefilterRemovesAliasing) {
    const cg::ZonePlate plate{64, 1.0};
    const cg::AliasingMeasure point = cg::measureAliasing(
        prefilterAndSample(plate, 64, 64, cg::Kernel{cg::Filter::Box}, 1, 1), plate);
    const cg::AliasingMeasure gauss = cg::measureAliasing(
        prefilterAndSample(plate, 64, 64, cg::Kernel{cg::Filter::Gaussian}, 1, 5), plate);
    EXPECT_GT(point.aliased, 0.8) << "point sampling should keep the aliased rings (§18.20)";
    EXPECT_LT(gauss.aliased, 0.05)
        << "through the gaussian the aliasing is " << gauss.aliased
        << (std::fabs(gauss.aliased - point.aliased) < 0.05
                ? ": the same as point sampling: no prefilter was applied; filter the fine grid "
                  "with discreteKernel(kernel, scale * m) before keeping the centres (§18.20)"
                : ": filter the fine grid with discreteKernel(kernel, scale * m), rows and "
                  "columns (§18.20)");
    EXPECT_GT(gauss.passband, 0.5) << "the gaussian at scale 1 should keep most of the low "
                                      "frequencies; a filter too wide blurs them away (§18.19)";
}

// ---------------------------------------------------------------- Images

TEST(Images, Task4_Borders) {
    cg::testing::expectMatchesReference(
        "borders", cg::toImage(bordersPicture()),
        "the test card blurred by a wide gaussian with the zero, clamp, wrap and mirror borders: "
        "zero darkens every edge, clamp and mirror keep the white corner square bright, wrap "
        "brings it back at the opposite edges (§18.3)");
}

TEST(Images, Task4_Kernels) {
    cg::testing::expectMatchesReference(
        "kernels", cg::toImage(kernelsPicture()),
        "the test card, then box, tent, gaussian, mitchell and lanczos3 at scale 3: blurs of "
        "different softness, mitchell and lanczos3 with faint rings at the edges (negative "
        "lobes); a shifted panel is an origin off by one (§18.4-18.5)");
}

TEST(Images, Task7_ZonePlate) {
    cg::testing::expectMatchesReference(
        "zoneplate", cg::toImage(zonePlatePicture()),
        "the zone plate point-sampled (false rings beyond the middle: aliasing), then through "
        "the box, gaussian and lanczos3 prefilters (grey where the plate is finer than Nyquist) "
        "(§18.20)");
}
