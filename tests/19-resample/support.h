// Helpers shared by lab 19-resample's tests: seeded random grids and signals, OpenImageIO's
// ImageBufAlgo::resize (the reference the resize is held to) on a cg::Grid, and the largest
// difference between two grids.
//
// What OpenImageIO's resize does (read in its src/libOpenImageIO/imagebufalgo_xform.cpp,
// resize_ and get_resize_filter, and held to by these tests with Debian's 2.4): output pixel x's
// centre is (x + 1/2) / width of the full window, which both images share, so in input pixels it is
// (x + 1/2) inSize / outSize, and an input pixel's centre is at j + 1/2; the filter is created at
// its natural width times max(1, outSize / inSize) in output pixels and evaluated at outSize /
// inSize times the distance in input pixels: the kernel at scale max(1, inSize / outSize) in input
// pixels, as Task 19.2 has it. Taps run from floor(centre) - ceil(radius / ratio) to floor(centre)
// + ceil(radius / ratio), read with WrapClamp (the clamp border), their weights divided by their
// sum, rows and columns separately for a separable filter. It computes in float: the tests
// allow kOiioTolerance. One quirk: y's reach is ceil(x's filter radius / y's ratio), so when x
// shrinks and y enlarges y's kernel is cut short; the tests compare no such case.
//
// Its filters of the same names as cg::Kernel's: "box" (width 1; 1 at |x| = 1/2 where cg's is
// 1/2: at non-integer factors taps land there, so the box is compared at integer factors),
// "triangle" (cg's tent, width 2), "mitchell" (B = C = 1/3, width 4) and "lanczos3" (width 6). Its
// "gaussian" is another one (sigma = width / 4 = 0.75 cut at 2 sigma; cg's is sigma 1/2 cut at 3
// sigma), so the gaussian is left out here.
#pragma once
#include "cg/rng.h"
#include "cg/testing.h"
#include "resample.h"
#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <vector>

namespace resampletest {

using namespace resample;
using cg::Border;
using cg::Filter;

// The published tolerance against OpenImageIO, for values in [0, 1]: its positions and weights
// are floats (about 6e-8 relative: at 1000 pixels a centre is off by 6e-5 of a pixel), and the
// largest difference measured on the tests' grids is 6.6e-6 (handouts/19-resample.md).
constexpr double kOiioTolerance = 2e-5;

// The kernels OpenImageIO has under the same definition, and its names for them.
const std::vector<Filter> kSharedFilters = {Filter::Box, Filter::Tent, Filter::Mitchell,
                                            Filter::Lanczos3};
inline const char* oiioName(Filter f) {
    switch (f) {
    case Filter::Box:
        return "box";
    case Filter::Tent:
        return "triangle";
    case Filter::Mitchell:
        return "mitchell";
    case Filter::Lanczos3:
        return "lanczos3";
    default:
        return "";
    }
}

inline cg::Grid randomGrid(int w, int h, uint64_t seed) {
    cg::Rng rng(seed, 19);
    cg::Grid g(w, h);
    for (double& v : g.values)
        v = rng.uniformDouble();
    return g;
}

inline Signal randomSignal(int n, uint64_t seed) {
    return randomGrid(n, 1, seed).values;
}

// OpenImageIO's resize of the grid to width x height with the filter of that name at its
// default width, one thread. Defined in unit_test.cpp, the one test file that includes
// OpenImageIO's headers (they cost seconds to compile).
cg::Grid oiioResize(const cg::Grid& g, int width, int height, Filter f);

// The largest |a - b| (infinite for different sizes or a NaN) and where it is.
struct Difference {
    double largest = 0;
    int x = 0, y = 0;
};
inline Difference largestDifference(const cg::Grid& a, const cg::Grid& b) {
    Difference d;
    if (a.width != b.width || a.height != b.height) return {INFINITY, -1, -1};
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const double e = std::fabs(a.at(x, y) - b.at(x, y));
            if (!(e <= d.largest)) d = {std::isnan(e) ? INFINITY : e, x, y};
        }
    return d;
}

inline std::string show(const std::vector<double>& s, size_t most = 10) {
    std::ostringstream o;
    o.precision(6);
    o << "(";
    for (size_t i = 0; i < std::min(most, s.size()); ++i)
        o << (i ? ", " : "") << s[i];
    if (s.size() > most) o << ", ...";
    o << ")";
    return o.str();
}

// What a difference from OpenImageIO most likely means, by its size and place.
inline std::string oiioHint(const Difference& d, const cg::Grid& got, int inW, int inH) {
    if (d.largest == INFINITY && (d.x < 0))
        return "the result is " + std::to_string(got.width) + " x " + std::to_string(got.height) +
               ", not the size asked for (§19.4)";
    std::string where = "at (" + std::to_string(d.x) + ", " + std::to_string(d.y) + ")";
    if (d.largest > 2e-4 && d.largest < 2.5 / 255)
        return where + ": differences of the order of 1/255 everywhere: is the intermediate of "
                       "the two passes rounded to 8 bits? Keep it in full precision (§19.6)";
    return where +
           ": check the pixel centres (Task 19.1, (i + 1/2) in / out - 1/2), the "
           "kernel's scale (Task 19.2) and the weights' sum (Task 19.3) first; input " +
           std::to_string(inW) + " x " + std::to_string(inH) + " (§19.2-19.5)";
}

} // namespace resampletest
