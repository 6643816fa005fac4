// Hidden variants of lab 18-sampling (instructor only: left out of the student release). Other
// sizes, seeds, kernels and plates than the visible tests use, so a submission that special-cases
// the visible cases loses these points.
#include "../support.h"

#include "pictures.h"

using namespace samplingtest;

namespace {
const char* kHint = "a hidden variant: check the task against other inputs than the visible tests";
}

TEST(Hidden, Task2_OtherSignalsAndKernels) {
    for (Border b : cg::kBorders)
        for (auto [n, taps, origin] : {std::tuple{13, 8, 7}, std::tuple{2, 5, 0}}) {
            const Signal f = randomSignal(n, 9180 + n);
            const Taps h = randomTaps(taps, origin, 9190 + taps);
            EXPECT_LE(largestDifference(convolve(f, h, b), referenceConvolve(f, h, b)), 1e-14)
                << cg::borderName(b) << ". " << kHint;
        }
}

TEST(Hidden, Task5_PrimeAndOddSizes) {
    for (int n : {1, 7, 97, 211, 243}) {
        const Spectrum x = randomComplex(n, 9150 + n);
        EXPECT_LE(largestDifference(dft(x), fftwForward(x)), 2e-13 * n)
            << "n = " << n << ". " << kHint;
        EXPECT_LE(largestDifference(inverseDft(x), fftwInverse(x)), 2e-13 * n)
            << "n = " << n << ". " << kHint;
    }
}

TEST(Hidden, Task6_OtherBandLimitedSignal) {
    const int n = 27;
    const auto f = [&](double x) {
        return -0.2 + 0.4 * std::sin(2 * kPi * 13 * x / n) + 0.1 * std::cos(2 * kPi * 5 * x / n);
    };
    Signal s(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i)
        s[size_t(i)] = f(i);
    const std::vector<double> xs = {0.1, 12.6, 26.9};
    const Signal got = bandLimitedInterpolate(s, xs);
    for (size_t i = 0; i < xs.size(); ++i)
        EXPECT_NEAR(got[i], f(xs[i]), 1e-12) << kHint;
}

TEST(Hidden, Task7_OtherPlate) {
    const cg::ZonePlate plate{96, 0.8};
    const cg::Grid g = prefilterAndSample(plate, 96, 96, cg::Kernel{cg::Filter::Mitchell}, 1.5, 3);
    cg::testing::expectMatchesReferenceIn(CG_LAB_HIDDEN_REF_DIR, "zoneplate_other", cg::toImage(g),
                                          kHint, cg::testing::labThresholds());
}
