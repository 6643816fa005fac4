// Helpers shared by lab 18-sampling's tests: seeded random signals, FFTW's transforms (the
// reference the DFT is held to), the framework's border indexing (cg/border.h, by OpenImageIO's wrap modes: the reference for
// Task 18.1 and for the direct sums below), and convolution written from its definition by that
// indexing, for the checks of Tasks 18.2 and 18.4.
#pragma once
#include "cg/border.h"
#include "cg/rng.h"
#include "cg/testing.h"
#include "sampling.h"
#include <algorithm>
#include <cmath>
#include <fftw3.h>
#include <gtest/gtest.h>
#include <numbers>
#include <sstream>
#include <string>

namespace samplingtest {

using namespace sampling;
using cg::Border;
constexpr double kPi = std::numbers::pi;

inline Signal randomSignal(int n, uint64_t seed) {
    cg::Rng rng(seed, 18);
    Signal s(static_cast<size_t>(n));
    for (double& v : s)
        v = rng.uniformDouble() * 2 - 1;
    return s;
}

inline Spectrum randomComplex(int n, uint64_t seed) {
    cg::Rng rng(seed, 19);
    Spectrum s(static_cast<size_t>(n));
    for (Complex& v : s)
        v = Complex(rng.uniformDouble() * 2 - 1, rng.uniformDouble() * 2 - 1);
    return s;
}

inline Taps randomTaps(int n, int origin, uint64_t seed) {
    return Taps{randomSignal(n, seed), origin};
}

inline cg::Grid randomGrid(int w, int h, uint64_t seed) {
    cg::Grid g(w, h);
    g.values = randomSignal(w * h, seed);
    return g;
}

// FFTW's unscaled transform: FFTW_FORWARD is e^(-2 pi i j k / n), FFTW_BACKWARD e^(+...).
inline Spectrum fftw(const Spectrum& x, int sign) {
    const int n = int(x.size());
    fftw_complex* in = fftw_alloc_complex(size_t(n));
    fftw_complex* out = fftw_alloc_complex(size_t(n));
    fftw_plan plan = fftw_plan_dft_1d(n, in, out, sign, FFTW_ESTIMATE);
    for (int j = 0; j < n; ++j)
        in[j][0] = x[size_t(j)].real(), in[j][1] = x[size_t(j)].imag();
    fftw_execute(plan);
    Spectrum X(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k)
        X[size_t(k)] = Complex(out[k][0], out[k][1]);
    fftw_destroy_plan(plan);
    fftw_free(in);
    fftw_free(out);
    return X;
}
inline Spectrum fftwForward(const Spectrum& x) {
    return fftw(x, FFTW_FORWARD);
}
inline Spectrum fftwInverse(const Spectrum& X) {
    Spectrum x = fftw(X, FFTW_BACKWARD);
    for (Complex& v : x)
        v /= double(X.size());
    return x;
}

inline double largestDifference(const Spectrum& a, const Spectrum& b, size_t* where = nullptr) {
    double worst = 0;
    for (size_t k = 0; k < std::min(a.size(), b.size()); ++k)
        if (!(std::abs(a[k] - b[k]) <= worst)) {
            worst = std::isnan(std::abs(a[k] - b[k])) ? INFINITY : std::abs(a[k] - b[k]);
            if (where) *where = k;
        }
    return worst;
}

inline double largestDifference(const Signal& a, const Signal& b, size_t* where = nullptr) {
    double worst = 0;
    for (size_t k = 0; k < std::min(a.size(), b.size()); ++k)
        if (!(std::fabs(a[k] - b[k]) <= worst)) {
            worst = std::isnan(a[k] - b[k]) ? INFINITY : std::fabs(a[k] - b[k]);
            if (where) *where = k;
        }
    return worst;
}

// Convolution from its definition, (f * h)[i] = sum_j w[j] f[i - (j - origin)], the index by
// cg::borderIndex (not the student's).
inline Signal referenceConvolve(const Signal& f, const Taps& h, Border border) {
    Signal out(f.size());
    for (long i = 0; i < long(f.size()); ++i)
        for (size_t j = 0; j < h.weights.size(); ++j)
            out[size_t(i)] += h.weights[j] * cg::sampleAt(f, i - (long(j) - h.origin), border);
    return out;
}

inline cg::Grid referenceConvolve2D(const cg::Grid& image, const cg::Grid& kernel, int ox, int oy,
                                    Border border) {
    cg::Grid filtered(image.width, image.height);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            for (int v = 0; v < kernel.height; ++v)
                for (int u = 0; u < kernel.width; ++u)
                    filtered.at(x, y) +=
                        kernel.at(u, v) * cg::sampleAt(image, x - (u - ox), y - (v - oy), border);
    return filtered;
}

inline cg::Grid outerProduct(const Taps& horizontal, const Taps& vertical) {
    cg::Grid k(int(horizontal.weights.size()), int(vertical.weights.size()));
    for (int v = 0; v < k.height; ++v)
        for (int u = 0; u < k.width; ++u)
            k.at(u, v) = horizontal.weights[size_t(u)] * vertical.weights[size_t(v)];
    return k;
}

inline double largestDifference(const cg::Grid& a, const cg::Grid& b) {
    if (a.width != b.width || a.height != b.height) return INFINITY;
    return largestDifference(a.values, b.values);
}

inline std::string show(const Signal& s, size_t most = 12) {
    std::ostringstream o;
    o.precision(6);
    o << "(";
    for (size_t i = 0; i < std::min(most, s.size()); ++i)
        o << (i ? ", " : "") << s[i];
    if (s.size() > most) o << ", ...";
    o << ")";
    return o.str();
}

inline double sum(const std::vector<double>& w) {
    double s = 0;
    for (double v : w)
        s += v;
    return s;
}

} // namespace samplingtest
