// Lab 14-approximations: the student's conversions and over held to the field's own libraries,
// which no one here wrote: Imath's half (the type OpenEXR files store, Task 14.2), OpenImageIO's
// pixel conversions (what it does writing an 8-bit or half file, Tasks 14.1 and 14.2) and its
// ImageBufAlgo::over (Task 14.4). Only this file includes OpenImageIO's headers.
#include "support.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

using namespace approx;
using namespace aptest;

namespace {

// Why an encoding differs from Imath's, from where the value lies: a hint only where the
// evidence points (the two neighbouring halves, the midpoint, the range).
std::string whyHalfDiffers(float v, std::uint16_t got, std::uint16_t want) {
    const unsigned g = got & 0x7fffu, w = want & 0x7fffu;
    if ((got ^ want) & 0x8000u) return "the sign bit is lost (§14.3.2)";
    if (w == 0x7c00u && g == 0x7bffu)
        return "clamped to 65504: a value that rounds past the largest half is infinity "
               "(§14.3.2)";
    if (w == 0x7c00u) return "past 65504 the half is infinity, 0x7c00 (§14.3.2)";
    if (w < 0x0400u && g == 0 && w != 0)
        return "flushed to 0: below 2^-14 a value becomes a denormal, in steps of 2^-24 "
               "(§14.3.2)";
    const double a = std::fabs(double(v));
    const double lo = std::fabs(double(imathDecode(std::uint16_t(std::min(g, w)))));
    const double hi = std::fabs(double(imathDecode(std::uint16_t(std::min(g, w) + 1))));
    if ((g == w + 1 || w == g + 1) && a == 0.5 * (lo + hi))
        return "a tie, exactly halfway between two halves, goes to the even fraction (round "
               "to nearest even, §14.3.2)";
    if (g + 1 == w)
        return "rounded down: are the dropped bits truncated instead of rounded to "
               "the nearest (§14.3.2)?";
    if (w + 1 == g) return "rounded up past the nearest half (§14.3.2)";
    return "1 sign bit, 5 exponent bits (bias 15), 10 fraction bits (§14.3.2)";
}

// Every half, every midpoint between neighbouring halves (the ties), a float either side of
// each midpoint, and random floats of every exponent from 2^-30 to 2^20.
std::vector<float> halfTestValues() {
    std::vector<float> v;
    for (unsigned h = 0; h < 0x7c00u; ++h) {
        const float a = imathDecode(std::uint16_t(h));
        v.push_back(a);
        if (h + 1 < 0x7c00u) {
            const float mid = float(0.5 * (double(a) + double(imathDecode(std::uint16_t(h + 1)))));
            v.push_back(mid);
            v.push_back(std::nextafter(mid, 0.0f));
            v.push_back(std::nextafter(mid, 1e9f));
        }
    }
    v.push_back(65520.0f);
    v.push_back(std::nextafter(65520.0f, 0.0f));
    Words words{14u};
    for (int i = 0; i < 50000; ++i) {
        const std::uint32_t exponent = 127 - 30 + words.next() % 51;
        const std::uint32_t bits = (words.next() & 0x807fffffu) | (exponent << 23);
        v.push_back(fromBits(bits));
    }
    const std::size_t n = v.size();
    for (std::size_t i = 0; i < n; i += 3)
        v.push_back(-v[i]);
    return v;
}

approx::Rgba oiioOver(const approx::Rgba& front, const approx::Rgba& back) {
    const OIIO::ImageSpec spec(1, 1, 4, OIIO::TypeDesc::FLOAT);
    OIIO::ImageBuf a(spec), b(spec);
    const float fa[4] = {float(front.r), float(front.g), float(front.b), float(front.a)};
    const float fb[4] = {float(back.r), float(back.g), float(back.b), float(back.a)};
    a.setpixel(0, 0, fa);
    b.setpixel(0, 0, fb);
    const OIIO::ImageBuf r = OIIO::ImageBufAlgo::over(a, b);
    float out[4];
    r.getpixel(0, 0, out);
    return {out[0], out[1], out[2], out[3]};
}

} // namespace

// OpenImageIO writing a float image to an 8-bit file: clamp(v * 255 + 0.5) truncated, that is
// v * 255 rounded to the nearest code. Its float arithmetic may round a value within about
// 1e-5 of a halfway point the other way, so those are left out.
TEST(Unit, Task1_MatchesOpenImageIO) {
    std::vector<float> v;
    for (int i = 0; i <= 240000; ++i)
        v.push_back(-0.1f + 1.2f * float(i) / 240000.0f);
    std::vector<std::uint8_t> oiio(v.size());
    ASSERT_TRUE(OIIO::convert_pixel_values(OIIO::TypeDesc::FLOAT, v.data(), OIIO::TypeDesc::UINT8,
                                           oiio.data(), int(v.size())));
    int checked = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
        const double scaled = double(v[i]) * 255;
        if (std::fabs(scaled - std::floor(scaled) - 0.5) < 1e-4) continue;
        ++checked;
        const int got = encodeUnorm8(v[i]), want = oiio[i];
        ASSERT_EQ(got, want) << "encodeUnorm8(" << v[i] << "): OpenImageIO stores code " << want
                             << (got + 1 == want ? "; yours is one lower: is v * 255 truncated "
                                                   "instead of rounded (§14.3.1)?"
                                                 : "; clamp to [0, 1], then round v * 255 "
                                                   "(§14.3.1)");
    }
    EXPECT_GT(checked, 200000);
    std::vector<float> back(256);
    std::vector<std::uint8_t> codes(256);
    for (int k = 0; k < 256; ++k)
        codes[std::size_t(k)] = std::uint8_t(k);
    ASSERT_TRUE(OIIO::convert_pixel_values(OIIO::TypeDesc::UINT8, codes.data(),
                                           OIIO::TypeDesc::FLOAT, back.data(), 256));
    for (int k = 0; k < 256; ++k)
        ASSERT_NEAR(decodeUnorm8(std::uint8_t(k)), back[std::size_t(k)], 1e-7)
            << "OpenImageIO reads code " << k << " as " << back[std::size_t(k)] << " (§14.3.1)";
}

// Imath's half, bit for bit, on every half, every tie and its neighbours, and random floats.
TEST(Unit, Task2_EncodesLikeImath) {
    for (float v : halfTestValues()) {
        const std::uint16_t got = encodeHalf(v), want = imathEncode(v);
        ASSERT_EQ(hex(got), hex(want))
            << "encodeHalf(" << std::hexfloat << v << std::defaultfloat << " = " << v
            << "): Imath's half is " << hex(want) << ": " << whyHalfDiffers(v, got, want);
    }
}

// Every one of the 65536 patterns, against Imath's conversion to float.
TEST(Unit, Task2_DecodesLikeImath) {
    for (unsigned h = 0; h < 65536; ++h) {
        const float got = decodeHalf(std::uint16_t(h)), want = imathDecode(std::uint16_t(h));
        if (std::isnan(want)) {
            ASSERT_TRUE(std::isnan(got)) << hex(h) << " is a NaN pattern (exponent 31, "
                                         << "fraction not 0) (§14.3.2)";
            continue;
        }
        ASSERT_TRUE(got == want && std::signbit(got) == std::signbit(want))
            << "decodeHalf(" << hex(h) << ") = " << got << ", Imath reads " << want
            << ((h & 0x7c00u) == 0 ? ": a denormal, 2^-14 (f / 1024), no hidden 1 (§14.3.2)"
                                   : ": 2^(e - 15) (1 + f / 1024) (§14.3.2)");
    }
}

// OpenImageIO converting a float buffer to half (what it does writing a half EXR) and back.
TEST(Unit, Task2_MatchesOpenImageIOBuffers) {
    const std::vector<float> v = halfTestValues();
    std::vector<std::uint16_t> halves(v.size());
    ASSERT_TRUE(OIIO::convert_pixel_values(OIIO::TypeDesc::FLOAT, v.data(), OIIO::TypeDesc::HALF,
                                           halves.data(), int(v.size())));
    for (std::size_t i = 0; i < v.size(); ++i) {
        const std::uint16_t got = encodeHalf(v[i]);
        ASSERT_EQ(hex(got), hex(halves[i]))
            << "encodeHalf(" << v[i] << "): OpenImageIO stores " << hex(halves[i]) << ": "
            << whyHalfDiffers(v[i], got, halves[i]);
    }
}

// ImageBufAlgo::over on random premultiplied pixels (colour at most alpha), in float.
TEST(Unit, Task4_OverMatchesOpenImageIO) {
    Words words{1410u};
    for (int i = 0; i < 400; ++i) {
        const auto pixel = [&] {
            const double a = i % 7 == 0 ? 1.0 : words.uniform();
            return Rgba{a * words.uniform(), a * words.uniform(), a * words.uniform(), a};
        };
        const Rgba front = pixel(), back = pixel();
        const Rgba got = over(front, back), want = oiioOver(front, back);
        ASSERT_TRUE(near({got.r, got.g, got.b}, {want.r, want.g, want.b}, 1e-6) &&
                    std::fabs(got.a - want.a) < 1e-6)
            << "over((" << front.r << ", " << front.g << ", " << front.b << ", " << front.a
            << "), (" << back.r << ", " << back.g << ", " << back.b << ", " << back.a << ")): got ("
            << got.r << ", " << got.g << ", " << got.b << ", " << got.a << "), OpenImageIO gives ("
            << want.r << ", " << want.g << ", " << want.b << ", " << want.a
            << "). The colours are premultiplied already: front + (1 - front.a) "
            << "back, with no extra factor of alpha on the front (§14.10.2)";
    }
}
