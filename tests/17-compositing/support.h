// Helpers shared by lab 17-compositing's tests: test layers made from seeded random numbers,
// the conversion between the student's cg::Image and OpenImageIO's ImageBuf, and the references
// computed by OpenImageIO's ImageBufAlgo (its over, premult, unpremult, colorconvert, resize,
// computePixelStats, and its per-pixel arithmetic for the operators it has no function for).
#pragma once
#include "cg/rng.h"
#include "cg/testing.h"
#include "compositing.h"
#include "pictures.h"
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <sstream>
#include <string>

namespace comptest {

using comp::Op;
using comp::Rgba;
namespace IBA = OIIO::ImageBufAlgo;

// ---------------------------------------------------------------- cg::Image <-> ImageBuf

inline OIIO::ImageBuf toBuf(const cg::Image& image) {
    OIIO::ImageSpec spec(image.width, image.height, image.channels, OIIO::TypeDesc::FLOAT);
    if (image.channels == 4) spec.alpha_channel = 3;
    OIIO::ImageBuf buf(spec);
    buf.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, image.data.data());
    return buf;
}

inline cg::Image fromBuf(const OIIO::ImageBuf& buf) {
    EXPECT_FALSE(buf.has_error()) << "OpenImageIO: " << buf.geterror();
    cg::Image image(buf.spec().width, buf.spec().height, buf.spec().nchannels);
    buf.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, image.data.data());
    return image;
}

// ---------------------------------------------------------------- test layers

// A premultiplied layer of seeded random pixels: straight colour uniform in [0, 1), alpha
// uniform in [0, 1), except that every 7th pixel has alpha exactly 0 (and so colour 0) and
// every 5th alpha exactly 1.
inline cg::Image randomLayer(int width, int height, uint64_t seed) {
    cg::Rng rng(seed, 17);
    cg::Image image(width, height, 4);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const int k = y * width + x;
            Rgba s(rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform());
            if (k % 7 == 3) s.a = 0.0f;
            if (k % 5 == 1) s.a = 1.0f;
            comp::setPixel(image, x, y, Rgba(s.r * s.a, s.g * s.a, s.b * s.a, s.a));
        }
    return image;
}

// A layer as Task 17.5 stores it: straight sRGB-encoded colour in [0, 1), linear alpha;
// every 4th pixel opaque and every 9th transparent (its colour left as drawn).
inline cg::Image randomStoredLayer(int width, int height, uint64_t seed, bool opaque = false) {
    cg::Rng rng(seed, 18);
    cg::Image image(width, height, 4);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const int k = y * width + x;
            Rgba s(rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform());
            if (k % 4 == 2 || opaque) s.a = 1.0f;
            if (k % 9 == 5 && !opaque) s.a = 0.0f;
            comp::setPixel(image, x, y, s);
        }
    return image;
}

// ---------------------------------------------------------------- comparisons

struct Difference {
    double largest = 0; // over every channel of every pixel
    int x = 0, y = 0, channel = 0;
    long nonFinite = 0; // values of `got` that are NaN or infinite
    std::string where(const cg::Image& got, const cg::Image& want) const {
        std::ostringstream o;
        o.precision(9);
        o << "largest difference " << largest << " at pixel (" << x << ", " << y << ") channel "
          << "RGBA"[channel] << ": got (";
        for (int c = 0; c < 4; ++c)
            o << (c ? ", " : "") << got.pixel(x, y)[c];
        o << "), want (";
        for (int c = 0; c < 4; ++c)
            o << (c ? ", " : "") << want.pixel(x, y)[c];
        o << ")";
        if (nonFinite) o << "; " << nonFinite << " values are NaN or infinite";
        return o.str();
    }
};

inline Difference difference(const cg::Image& got, const cg::Image& want) {
    Difference d;
    for (int y = 0; y < want.height; ++y)
        for (int x = 0; x < want.width; ++x)
            for (int c = 0; c < want.channels; ++c) {
                const double g = got.pixel(x, y)[c], w = want.pixel(x, y)[c];
                if (!std::isfinite(g)) {
                    if (d.nonFinite++ == 0) d.x = x, d.y = y, d.channel = c;
                    d.largest = INFINITY;
                    continue;
                }
                if (std::fabs(g - w) > d.largest && std::isfinite(d.largest))
                    d.largest = std::fabs(g - w), d.x = x, d.y = y, d.channel = c;
            }
    return d;
}

// Expects got and want to agree within `tolerance` in every channel, sizes first.
inline void expectClose(const cg::Image& got, const cg::Image& want, double tolerance,
                        const std::string& hint) {
    ASSERT_EQ(got.channels, want.channels) << "channels. " << hint;
    ASSERT_EQ(got.width, want.width) << "width. " << hint;
    ASSERT_EQ(got.height, want.height) << "height. " << hint;
    const Difference d = difference(got, want);
    std::ostringstream tol; // 6 digits: 4e-07, not 3.9999999999999998e-07
    tol << tolerance;
    EXPECT_LE(d.largest, tolerance)
        << d.where(got, want) << " (tolerance " << tol.str() << "). " << hint;
}

inline std::string show(Rgba v) {
    std::ostringstream o;
    o.precision(9);
    o << "(" << v.r << ", " << v.g << ", " << v.b << ", " << v.a << ")";
    return o.str();
}

inline double largest(Rgba d) {
    return std::max({std::fabs(d.r), std::fabs(d.g), std::fabs(d.b), std::fabs(d.a)});
}

// Every channel within `tolerance` of the expected pixel.
inline void expectPixel(Rgba got, Rgba want, double tolerance, const std::string& hint) {
    EXPECT_LE(largest(got - want), tolerance)
        << "got " << show(got) << ", want " << show(want) << ". " << hint;
}

// Bit for bit the same pixel (an exact case: no rounding on the way).
inline bool same(Rgba a, Rgba b) {
    return a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a;
}

// ---------------------------------------------------------------- OpenImageIO's references

// The alpha of an RGBA image in all four channels, and one minus it (by invert, 1 - A:
// OpenImageIO 2.4's sub(1.0f, image) gives image - 1).
inline OIIO::ImageBuf alphaOf(const OIIO::ImageBuf& image) {
    const int order[4] = {3, 3, 3, 3};
    return IBA::channels(image, 4, order);
}
inline OIIO::ImageBuf oneMinusAlphaOf(const OIIO::ImageBuf& image) {
    return IBA::invert(alphaOf(image));
}

// a op b by ImageBufAlgo: its own over; the other operators as a Fa + b Fb by its mul, add and
// sub, with Porter and Duff's factors; plus by its add, alpha clamped to [0, 1] by its clamp.
inline cg::Image referenceComposite(Op op, const cg::Image& a, const cg::Image& b) {
    const OIIO::ImageBuf A = toBuf(a), B = toBuf(b);
    switch (op) {
    case Op::Over:
        return fromBuf(IBA::over(A, B));
    case Op::In:
        return fromBuf(IBA::mul(A, alphaOf(B)));
    case Op::Out:
        return fromBuf(IBA::mul(A, oneMinusAlphaOf(B)));
    case Op::Atop:
        return fromBuf(IBA::add(IBA::mul(A, alphaOf(B)), IBA::mul(B, oneMinusAlphaOf(A))));
    case Op::Xor:
        return fromBuf(IBA::add(IBA::mul(A, oneMinusAlphaOf(B)), IBA::mul(B, oneMinusAlphaOf(A))));
    case Op::Plus: {
        const float inf = std::numeric_limits<float>::infinity();
        return fromBuf(IBA::clamp(IBA::add(A, B), -inf, inf, /*clampalpha01=*/true));
    }
    }
    return {};
}

inline const char* name(Op op) {
    switch (op) {
    case Op::Over:
        return "over";
    case Op::In:
        return "in";
    case Op::Out:
        return "out";
    case Op::Atop:
        return "atop";
    case Op::Xor:
        return "xor";
    case Op::Plus:
        return "plus";
    }
    return "?";
}

constexpr Op kOps[6] = {Op::Over, Op::In, Op::Out, Op::Atop, Op::Xor, Op::Plus};

// Task 17.5 by ImageBufAlgo alone: decode the colour (colorconvert from sRGB to linear, alpha
// left alone), premult, over, unpremult, encode; or the same without the two conversions.
inline cg::Image referenceStoredOver(const cg::Image& a, const cg::Image& b, bool linearLight) {
    OIIO::ImageBuf A = toBuf(a), B = toBuf(b);
    if (linearLight) {
        A = IBA::colorconvert(A, "sRGB", "linear", /*unpremult=*/false);
        B = IBA::colorconvert(B, "sRGB", "linear", false);
    }
    OIIO::ImageBuf r = IBA::unpremult(IBA::over(IBA::premult(A), IBA::premult(B)));
    if (linearLight) r = IBA::colorconvert(r, "linear", "sRGB", false);
    return fromBuf(r);
}

// The mean of every channel, by ImageBufAlgo::computePixelStats (in double).
inline Rgba referenceMean(const cg::Image& image) {
    const auto stats = IBA::computePixelStats(toBuf(image));
    return Rgba(float(stats.avg[0]), float(stats.avg[1]), float(stats.avg[2]), float(stats.avg[3]));
}

// The mean of every channel as the student's Rgba sees it, accumulated in double.
inline glm::dvec4 mean(const cg::Image& image) {
    glm::dvec4 sum(0.0);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            sum += glm::dvec4(comp::pixelAt(image, x, y));
    return sum / (double(image.width) * image.height);
}

} // namespace comptest
