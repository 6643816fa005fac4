// Lab 18-sampling: discrete signals, convolution, the discrete Fourier transform, sampling and
// reconstruction, and aliasing (book chapter 18, §18.3-18.20).
//
// You write, in sampling.cpp: what a signal is beyond its ends (border modes), 1D convolution,
// filter kernels sampled into normalized weights, 2D filtering directly and separably, the DFT
// and its inverse, reconstruction of a continuous signal from its samples, and sampling a scene
// with a prefilter. The given driver filters a test card, draws a zone plate sampled with and
// without prefilters and measures its aliasing; the framework (cg/signal.h) gives the sample grid,
// the border modes' names, the continuous kernels, the zone plate and the aliasing measure.
//
// Conventions (every test depends on them):
//   - a 1D signal f has samples f[0] ... f[n-1]; sample i sits at x = i;
//   - a 2D signal is a cg::Grid: sample (x, y) at the centre (x + 1/2, y + 1/2) of its pixel,
//     row 0 at the top;
//   - a discrete filter (Taps) puts weights[j] at offset j - origin: origin is the tap at 0;
//   - the forward DFT is X[k] = sum_j x[j] e^(-2 pi i j k / n), unscaled; the inverse carries
//     the 1/n (FFTW's convention, which the tests compare with).
//
// This header is given: read it, don't edit it.
#pragma once
#include "cg/error.h"
#include "cg/signal.h"
#include "cg/todo.h" // CG_TODO, in the starter
#include <complex>
#include <functional>
#include <vector>

namespace sampling {

using Signal = std::vector<double>;
using Complex = std::complex<double>;
using Spectrum = std::vector<Complex>;

// A scene to sample: its value at a point of the plane (pixels, y down).
using Scene = std::function<double(double x, double y)>;

// Task 18.1 (§18.3): the sample 0 ... n - 1 that index i stands for under the border mode
// (cg/signal.h: zero, clamp, wrap, mirror with the edge sample repeated), or -1 where the mode is
// zero and i is outside. Any i, however far outside: a filter may be wider than the signal.
// Throws cg::InputError when n < 1.
long extendIndex(long i, long n, cg::Border border);

// A discrete filter: weights[j] is the weight at offset j - origin.
struct Taps {
    std::vector<double> weights;
    int origin = 0; // the index of the tap at offset 0
};

// Task 18.2 (§18.3-18.4): the convolution (f * h)[i] = sum_j weights[j] f[i - (j - origin)], for
// i = 0 ... n - 1, f extended beyond its ends by the border mode (Task 18.1). Note the minus: a
// kernel whose only weight is at offset +1 moves the signal one sample right, (f * h)[i] =
// f[i - 1]. An empty f gives an empty result. Throws cg::InputError when h has no weights or its
// origin is not one of them.
Signal convolve(const Signal& f, const Taps& h, cg::Border border);

// Task 18.3 (§18.4, §18.19): the continuous kernel at `scale` (in samples) as taps at the
// integer offsets j with |j| <= floor(radius * scale): weights proportional to kernel(j / scale),
// normalized so that they sum to 1, origin at j = 0. A normalized filter keeps a constant signal
// constant (its DFT at frequency 0 is 1). Throws cg::InputError unless scale is finite and > 0.
Taps discreteKernel(const cg::Kernel& kernel, double scale);

// Task 18.4 (§18.3, §18.5): 2D convolution, directly: out(x, y) = sum over (u, v) of
// kernel(u, v) image(x - (u - originX), y - (v - originY)), the image extended by the border
// mode on each axis. Throws cg::InputError for an empty kernel or an origin outside it.
cg::Grid convolve2D(const cg::Grid& image, const cg::Grid& kernel, int originX, int originY,
                    cg::Border border);
// Task 18.4: the same for the separable kernel kernel(u, v) = horizontal[u] vertical[v]: each
// row convolved with `horizontal` (Task 18.2's sum along x), then each column of that with
// `vertical`. Throws cg::InputError as Task 18.2 does.
cg::Grid filterSeparable(const cg::Grid& image, const Taps& horizontal, const Taps& vertical,
                         cg::Border border);

// Task 18.5 (§18.10-18.11, §18.16): the DFT, X[k] = sum_j x[j] e^(-2 pi i j k / n), k = 0 ...
// n - 1, by the sum itself (n^2 terms), and its inverse x[j] = (1/n) sum_k X[k] e^(+2 pi i j k /
// n). e^(2 pi i j k / n) depends on j k mod n alone: reduce it before forming the angle, or the
// cosine and sine of angles up to 2 pi n lose about log2(n) bits (the tests allow 1e-11 at n =
// 4096, where the plain angle is off by 1.6e-10). Throws cg::InputError for an empty input.
Spectrum dft(const Spectrum& x);
Spectrum inverseDft(const Spectrum& X);

// Task 18.6 (§18.6, §18.19): the continuous signal reconstructed from samples by a kernel at
// scale 1: sum over i of f[i] kernel(x - i), f extended by the border mode, over the samples
// within the kernel's support of x. Throws cg::InputError for no samples or x not finite.
double reconstruct(const Signal& samples, const cg::Kernel& kernel, cg::Border border, double x);
// Task 18.6 (§18.11.1, §18.18.1): the band-limited signal of period n through the samples, at
// each x: (1/n) sum_k X[k] e^(2 pi i k' x / n), X the DFT (Task 18.5) and k' the frequency k
// stands for, k for k < n/2 and k - n for k > n/2; for even n the Nyquist term k = n/2 is
// X[n/2] cos(pi x) (half at +n/2, half at -n/2). Returns the real part. Throws
// cg::InputError for no samples or an x that is not finite.
Signal bandLimitedInterpolate(const Signal& samples, const std::vector<double>& xs);

// Task 18.7 (§18.8, §18.20): a width x height picture of the scene through a prefilter. Sample
// the scene on a grid `supersamples` times finer than the pixels (fine sample (i, j) at ((i +
// 1/2) / m, (j + 1/2) / m), m = supersamples, reaching far enough past the picture's edges for
// the filter), filter it separably with discreteKernel(kernel, scale * m) (Tasks 18.3-18.4),
// and keep the fine sample at each pixel's centre (x + 1/2, y + 1/2). With m = 1 and the box at
// scale 1 (one tap) this is point sampling: the scene at the pixel centres. Throws
// cg::InputError unless width, height >= 1, m is odd and in [1, 15], and scale is finite, > 0.
cg::Grid prefilterAndSample(const Scene& scene, int width, int height, const cg::Kernel& kernel,
                            double scale, int supersamples);

} // namespace sampling
