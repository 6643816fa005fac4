// Lab 18-sampling: your file. Book chapter 18, "Images and Signal Processing" (§18.3-18.20).
//
// Tasks, in order (handouts/18-sampling.md has the details and the pictures):
//   18.1 extendIndex           what a signal is beyond its ends: zero, clamp, wrap, mirror
//   18.2 convolve              1D discrete convolution with a border mode
//   18.3 discreteKernel        a continuous filter kernel as normalized taps
//   18.4 filterSeparable       2D convolution, directly and as rows then columns
//   18.5 dft                   the discrete Fourier transform and its inverse, by the sum
//   18.6 reconstruct           a continuous signal from samples: by a kernel, and band-limited
//   18.7 prefilterAndSample    sampling a scene through a prefilter, against aliasing
//
// Each CG_TODO throws "not implemented" until you replace it with your code.
#include "sampling.h"

#include <cmath>
#include <numbers>
#include <string>

namespace sampling {

// Task 18.1 (§18.3): inside, i itself; outside, by the mode. C++'s % keeps the sign of i.
long extendIndex(long i, long n, cg::Border border) {
    CG_TODO("Task 18.1: i itself inside; outside, -1, the nearest end, i mod n or the mirror");
}

// Task 18.2 (§18.3-18.4): for each i, sum weights[j] f[i - (j - origin)], the index extended.
Signal convolve(const Signal& f, const Taps& h, cg::Border border) {
    CG_TODO("Task 18.2: for each i, the sum of weights[j] f[i - (j - origin)], extended");
}

// Task 18.3 (§18.4, §18.19): sample kernel(j / scale) for |j| <= floor(radius * scale), then
// divide by the sum.
Taps discreteKernel(const cg::Kernel& kernel, double scale) {
    CG_TODO("Task 18.3: kernel(j / scale) for |j| <= floor(radius * scale), divided by the sum");
}

// Task 18.4 (§18.3, §18.5): four nested loops; the image extended on each axis.
cg::Grid convolve2D(const cg::Grid& image, const cg::Grid& kernel, int originX, int originY,
                    cg::Border border) {
    CG_TODO("Task 18.4: the double sum over the kernel, the image extended on each axis");
}

// Task 18.4 (§18.5): every row by convolve, then every column of the result.
cg::Grid filterSeparable(const cg::Grid& image, const Taps& horizontal, const Taps& vertical,
                         cg::Border border) {
    CG_TODO("Task 18.4: every row convolved with horizontal, then every column with vertical");
}

// Task 18.5 (§18.10-18.11): the sum with e^(-2 pi i j k / n), unscaled.
Spectrum dft(const Spectrum& x) {
    CG_TODO("Task 18.5: X[k] = sum_j x[j] e^(-2 pi i j k / n)");
}

// Task 18.5 (§18.16): the sum with e^(+2 pi i j k / n), times 1/n.
Spectrum inverseDft(const Spectrum& X) {
    CG_TODO("Task 18.5: x[j] = (1/n) sum_k X[k] e^(+2 pi i j k / n)");
}

// Task 18.6 (§18.6, §18.19): the samples i with |x - i| <= radius, each weighted by kernel(x - i).
double reconstruct(const Signal& samples, const cg::Kernel& kernel, cg::Border border, double x) {
    CG_TODO("Task 18.6: the samples within the support, each times kernel(x - i)");
}

// Task 18.6 (§18.11.1, §18.18.1): the DFT once, then the sum of its waves at each x, each bin
// at the frequency it stands for, in (-n/2, n/2].
Signal bandLimitedInterpolate(const Signal& samples, const std::vector<double>& xs) {
    CG_TODO("Task 18.6: the DFT, then its waves at x, each bin at its frequency in (-n/2, n/2]");
}

// Task 18.7 (§18.8, §18.20): the fine grid with a margin of the filter's reach, filtered by
// rows and columns, then the fine sample at each pixel's centre.
cg::Grid prefilterAndSample(const Scene& scene, int width, int height, const cg::Kernel& kernel,
                            double scale, int supersamples) {
    CG_TODO("Task 18.7: a fine grid with a margin, filtered separably, kept at the pixel centres");
}

} // namespace sampling
