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
    if (n < 1)
        throw cg::InputError("extendIndex: a signal needs a sample, not " + std::to_string(n));
    if (i >= 0 && i < n) return i;
    switch (border) {
    case cg::Border::Zero:
        return -1;
    case cg::Border::Clamp:
        return i < 0 ? 0 : n - 1;
    case cg::Border::Wrap:
        return ((i % n) + n) % n; // i % n is in (-n, n)
    case cg::Border::Mirror: {
        const long period = 2 * n; // the signal, then the signal reversed
        const long k = ((i % period) + period) % period;
        return k < n ? k : period - 1 - k;
    }
    }
    return -1;
}

// Task 18.2 (§18.3-18.4): for each i, sum weights[j] f[i - (j - origin)], the index extended.
Signal convolve(const Signal& f, const Taps& h, cg::Border border) {
    if (h.weights.empty()) throw cg::InputError("convolve: the filter has no taps");
    if (h.origin < 0 || size_t(h.origin) >= h.weights.size())
        throw cg::InputError("convolve: the origin " + std::to_string(h.origin) +
                             " is not one of the " + std::to_string(h.weights.size()) + " taps");
    const long n = long(f.size());
    Signal out(f.size(), 0.0);
    for (long i = 0; i < n; ++i) {
        double sum = 0;
        for (size_t j = 0; j < h.weights.size(); ++j) {
            const long k = extendIndex(i - (long(j) - h.origin), n, border);
            if (k >= 0) sum += h.weights[j] * f[size_t(k)];
        }
        out[size_t(i)] = sum;
    }
    return out;
}

// Task 18.3 (§18.4, §18.19): sample kernel(j / scale) for |j| <= floor(radius * scale), then
// divide by the sum.
Taps discreteKernel(const cg::Kernel& kernel, double scale) {
    if (!std::isfinite(scale) || scale <= 0)
        throw cg::InputError("discreteKernel: the scale must be finite and > 0, not " +
                             std::to_string(scale));
    const int r = int(std::floor(kernel.radius() * scale));
    Taps taps;
    taps.origin = r;
    taps.weights.resize(size_t(2 * r + 1));
    double sum = 0;
    for (int j = -r; j <= r; ++j) {
        const double w = kernel(j / scale);
        taps.weights[size_t(j + r)] = w;
        sum += w;
    }
    for (double& w : taps.weights)
        w /= sum;
    return taps;
}

// Task 18.4 (§18.3, §18.5): four nested loops; the image extended on each axis.
cg::Grid convolve2D(const cg::Grid& image, const cg::Grid& kernel, int originX, int originY,
                    cg::Border border) {
    if (kernel.width < 1 || kernel.height < 1)
        throw cg::InputError("convolve2D: the kernel has no taps");
    if (originX < 0 || originX >= kernel.width || originY < 0 || originY >= kernel.height)
        throw cg::InputError("convolve2D: the origin (" + std::to_string(originX) + ", " +
                             std::to_string(originY) + ") is outside the kernel");
    cg::Grid out(image.width, image.height);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            double sum = 0;
            for (int v = 0; v < kernel.height; ++v) {
                const long sy = extendIndex(y - (v - originY), image.height, border);
                if (sy < 0) continue;
                for (int u = 0; u < kernel.width; ++u) {
                    const long sx = extendIndex(x - (u - originX), image.width, border);
                    if (sx >= 0) sum += kernel.at(u, v) * image.at(int(sx), int(sy));
                }
            }
            out.at(x, y) = sum;
        }
    return out;
}

// Task 18.4 (§18.5): every row by convolve, then every column of the result.
cg::Grid filterSeparable(const cg::Grid& image, const Taps& horizontal, const Taps& vertical,
                         cg::Border border) {
    for (const Taps* h : {&horizontal, &vertical})
        if (h->weights.empty() || h->origin < 0 || size_t(h->origin) >= h->weights.size())
            throw cg::InputError("filterSeparable: a filter with no taps, or its origin outside "
                                 "them");
    cg::Grid rows(image.width, image.height), out(image.width, image.height);
    Signal line(static_cast<size_t>(image.width));
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x)
            line[size_t(x)] = image.at(x, y);
        const Signal filtered = convolve(line, horizontal, border);
        for (int x = 0; x < image.width; ++x)
            rows.at(x, y) = filtered[size_t(x)];
    }
    Signal column(static_cast<size_t>(image.height));
    for (int x = 0; x < image.width; ++x) {
        for (int y = 0; y < image.height; ++y)
            column[size_t(y)] = rows.at(x, y);
        const Signal filtered = convolve(column, vertical, border);
        for (int y = 0; y < image.height; ++y)
            out.at(x, y) = filtered[size_t(y)];
    }
    return out;
}

// Task 18.5 (§18.10-18.11): the sum with e^(-2 pi i j k / n), unscaled.
Spectrum dft(const Spectrum& x) {
    if (x.empty()) throw cg::InputError("dft: no samples");
    const size_t n = x.size();
    // The n twiddles e^(-2 pi i m / n), once. Term (j, k) takes m = j k mod n, advanced by k a
    // step (exact in integers): every angle stays in [0, 2 pi), where cos and sin are good to an
    // ulp (2 pi j k / n itself, near 2 pi n, would carry about n ulps of 2 pi), and each of the
    // n^2 terms costs a complex multiply-add, not a cosine and a sine.
    Spectrum twiddle(n);
    for (size_t m = 0; m < n; ++m) {
        const double angle = -2 * std::numbers::pi * double(m) / double(n);
        twiddle[m] = Complex(std::cos(angle), std::sin(angle));
    }
    Spectrum X(n);
    for (size_t k = 0; k < n; ++k) {
        Complex sum = 0;
        size_t m = 0; // j k mod n
        for (size_t j = 0; j < n; ++j) {
            sum += x[j] * twiddle[m];
            m += k;
            if (m >= n) m -= n;
        }
        X[k] = sum;
    }
    return X;
}

// Task 18.5 (§18.16): the sum with e^(+2 pi i j k / n), times 1/n.
Spectrum inverseDft(const Spectrum& X) {
    if (X.empty()) throw cg::InputError("inverseDft: no coefficients");
    // e^(+i a) is the conjugate of e^(-i a): the inverse is conj(dft(conj(X))) / n.
    Spectrum x(X.size());
    for (size_t k = 0; k < X.size(); ++k)
        x[k] = std::conj(X[k]);
    x = dft(x);
    for (Complex& v : x)
        v = std::conj(v) / double(X.size());
    return x;
}

// Task 18.6 (§18.6, §18.19): the samples i with |x - i| <= radius, each weighted by kernel(x - i).
double reconstruct(const Signal& samples, const cg::Kernel& kernel, cg::Border border, double x) {
    if (samples.empty()) throw cg::InputError("reconstruct: no samples");
    if (!std::isfinite(x)) throw cg::InputError("reconstruct: x must be finite");
    const long n = long(samples.size());
    const long first = long(std::ceil(x - kernel.radius())),
               last = long(std::floor(x + kernel.radius()));
    double sum = 0;
    for (long i = first; i <= last; ++i) {
        const long k = extendIndex(i, n, border);
        if (k >= 0) sum += samples[size_t(k)] * kernel(x - double(i));
    }
    return sum;
}

// Task 18.6 (§18.11.1, §18.18.1): the DFT once, then the sum of its waves at each x, each bin
// at the frequency it stands for, in (-n/2, n/2].
Signal bandLimitedInterpolate(const Signal& samples, const std::vector<double>& xs) {
    if (samples.empty()) throw cg::InputError("bandLimitedInterpolate: no samples");
    const long n = long(samples.size());
    const Spectrum X = dft(Spectrum(samples.begin(), samples.end()));
    Signal out;
    out.reserve(xs.size());
    for (double x : xs) {
        if (!std::isfinite(x)) throw cg::InputError("bandLimitedInterpolate: x must be finite");
        double sum = 0;
        for (long k = 0; k < n; ++k) {
            if (2 * k == n) { // the Nyquist bin: half at +n/2, half at -n/2
                sum += X[size_t(k)].real() * std::cos(std::numbers::pi * x);
                continue;
            }
            const double frequency = 2 * k < n ? double(k) : double(k - n);
            const double angle = 2 * std::numbers::pi * frequency * x / double(n);
            sum += (X[size_t(k)] * Complex(std::cos(angle), std::sin(angle))).real();
        }
        out.push_back(sum / double(n));
    }
    return out;
}

// Task 18.7 (§18.8, §18.20): the fine grid with a margin of the filter's reach, filtered by
// rows and columns, then the fine sample at each pixel's centre.
cg::Grid prefilterAndSample(const Scene& scene, int width, int height, const cg::Kernel& kernel,
                            double scale, int supersamples) {
    if (width < 1 || height < 1)
        throw cg::InputError("prefilterAndSample: a picture of " + std::to_string(width) + " x " +
                             std::to_string(height) + " pixels");
    const int m = supersamples;
    if (m < 1 || m > 15 || m % 2 == 0)
        throw cg::InputError("prefilterAndSample: supersamples must be odd, 1 to 15, not " +
                             std::to_string(m));
    if (!std::isfinite(scale) || scale <= 0)
        throw cg::InputError("prefilterAndSample: the scale must be finite and > 0");
    const Taps taps = discreteKernel(kernel, scale * m);
    const int margin = taps.origin; // the filter reaches this many fine samples each way
    cg::Grid fine(width * m + 2 * margin, height * m + 2 * margin);
    for (int j = 0; j < fine.height; ++j)
        for (int i = 0; i < fine.width; ++i)
            fine.at(i, j) = scene((i - margin + 0.5) / m, (j - margin + 0.5) / m);
    const cg::Grid filtered = filterSeparable(fine, taps, taps, cg::Border::Zero);
    cg::Grid out(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) // pixel centre x + 1/2 = (i - margin + 1/2) / m
            out.at(x, y) = filtered.at(margin + m * x + (m - 1) / 2, margin + m * y + (m - 1) / 2);
    return out;
}

} // namespace sampling
