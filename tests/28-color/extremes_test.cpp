// Lab 28-color: extremes (handouts/README.md: out-of-gamut colours, zero luminance,
// monochromatic light at the ends of the visible range) and bad input. Each test names the
// failure it guards against.
#include "support.h"
#include <limits>

using namespace color;
using namespace ctest;

namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

// Light of one wavelength: 1 at nm on the observer's 1 nm grid, 0 at every other.
cg::Spectrum monochromatic(double nm) {
    return cg::Spectrum(cg::wavelengthGrid(nm, nm, 1), {1.0});
}
} // namespace

// ---------------------------------------------------------------- Task 28.1

// Guards against: an off-by-one at the ends of the observer's table (360 and 830 nm), and
// reading past it for light outside 360-830 nm (which the observer cannot see: XYZ 0).
TEST(Extremes, Task1_MonochromaticLightAtTheEnds) {
    const cg::ColourMatchingFunctions& cmf = cg::cie1931();
    for (double nm : {360.0, 361.0, 555.0, 829.0, 830.0}) {
        const XYZ want(cmf.xBar.at(nm), cmf.yBar.at(nm), cmf.zBar.at(nm)); // times 1 nm
        EXPECT_TRUE(near(lightXYZ(monochromatic(nm), cmf), want, 1e-15))
            << nm << " nm: one sample of the table times 1 nm";
    }
    for (double nm : {300.0, 359.0, 831.0, 1000.0})
        EXPECT_EQ(lightXYZ(monochromatic(nm), cmf), XYZ(0.0))
            << nm << " nm is outside the observer's table: no colour, exactly 0";
}

// Guards against: NaN or a wrong white from a black surface; a reflectance that stops before
// the observer's range ends (0 beyond its last sample, cg::Spectrum's convention).
TEST(Extremes, Task1_BlackAndPartialReflectances) {
    const cg::ColourMatchingFunctions cmf = cg::cie1931(grid5nm());
    EXPECT_EQ(objectXYZ(cg::constantSpectrum(grid5nm(), 0), cg::cieD65(), cmf), XYZ(0.0))
        << "a black surface reflects nothing";
    const cg::Spectrum blueHalf(cg::wavelengthGrid(380, 500, 5),
                                std::vector<double>(25, 1.0)); // 1 from 380 to 500 nm, then 0
    const XYZ c = objectXYZ(blueHalf, cg::cieD65(), cmf);
    EXPECT_TRUE(finite(c));
    EXPECT_GT(c.z, c.y) << "a reflectance of 1 below 500 nm and 0 above is blue";
    EXPECT_LT(c.y, 0.5);
}

// ---------------------------------------------------------------- Task 28.2

// Guards against: 0 / 0 at zero luminance. Black has no chromaticity; the convention is
// sRGB's white (the greys'), never NaN; a chromaticity with y = 0 has no XYZ of luminance > 0.
TEST(Extremes, Task2_ZeroLuminance) {
    const Chromaticity black = chromaticity(XYZ(0.0));
    EXPECT_EQ(black.x, kD65White.x) << "black: x is 0 / 0; the convention is D65's x, not NaN";
    EXPECT_EQ(black.y, kD65White.y) << "black: y is 0 / 0; the convention is D65's y, not NaN";
    const Chromaticity odd = chromaticity(XYZ(-0.5, 0.2, 0.3)); // X + Y + Z = 0
    EXPECT_EQ(odd.x, kD65White.x) << "X + Y + Z = 0: the same convention";
    EXPECT_EQ(fromChromaticity({0.3, 0.0}, 1.0), XYZ(0.0)) << "y = 0: (0, 0, 0), not infinity";
    EXPECT_EQ(fromChromaticity({0.3, 0.3}, 0.0), XYZ(0.0)) << "Y = 0 is black";
}

// Guards against: the locus's ends going astray (x / (X + Y) instead of x / (X + Y + Z) moves
// the blue end most). CIE 15 tabulates the chromaticity of monochromatic light: 360 nm
// (0.17556, 0.00529), 380 nm (0.17411, 0.00496), 780 and 830 nm (0.73469, 0.26531).
TEST(Extremes, Task2_MonochromaticEndsOfTheLocus) {
    const cg::ColourMatchingFunctions& cmf = cg::cie1931();
    const struct {
        double nm, x, y;
    } ends[] = {{360, 0.17556, 0.00529},
                {380, 0.17411, 0.00496},
                {780, 0.73469, 0.26531},
                {830, 0.73469, 0.26531}};
    for (const auto& e : ends) {
        const Chromaticity c =
            chromaticity(XYZ(cmf.xBar.at(e.nm), cmf.yBar.at(e.nm), cmf.zBar.at(e.nm)));
        EXPECT_NEAR(c.x, e.x, 6e-6) << e.nm << " nm: x = X / (X + Y + Z) (§28.8.1)";
        EXPECT_NEAR(c.y, e.y, 6e-6) << e.nm << " nm: y = Y / (X + Y + Z) (§28.8.1)";
    }
}

// ---------------------------------------------------------------- Task 28.3

// Guards against: clamping in the matrix step, which would hide that a spectral colour is
// outside the gamut. Monochromatic 520 nm light needs negative red in sRGB.
TEST(Extremes, Task3_SpectralColoursHaveNegativeChannels) {
    const cg::ColourMatchingFunctions& cmf = cg::cie1931();
    const XYZ green(cmf.xBar.at(520), cmf.yBar.at(520), cmf.zBar.at(520));
    const RGB rgb = xyzToLinearSrgb(green);
    EXPECT_LT(rgb.r, -0.1) << "520 nm is far outside sRGB's triangle: red must come out negative";
    EXPECT_TRUE(near(linearSrgbToXYZ(rgb), green, 1e-12)) << "and back, exactly: no clamping";
}

// ---------------------------------------------------------------- Task 28.4

// Guards against: pow of a negative number (NaN), values past the curve's ends, and a curve
// that misses its own joint (0.0031308 and 0.04045) or the 8-bit codes.
TEST(Extremes, Task4_EndsJointAndEightBits) {
    EXPECT_EQ(srgbEncode(0.0), 0.0);
    EXPECT_NEAR(srgbEncode(1.0), 1.0, 1e-15);
    EXPECT_EQ(srgbEncode(-0.5), 0.0) << "below 0: clamped to 0, not pow(-0.5, 1/2.4) = NaN";
    EXPECT_EQ(srgbEncode(2.0), srgbEncode(1.0)) << "above 1: clamped to 1";
    EXPECT_EQ(srgbEncode(kNaN), 0.0) << "NaN gives 0";
    EXPECT_EQ(srgbDecode(-0.5), 0.0);
    EXPECT_EQ(srgbDecode(kNaN), 0.0);
    EXPECT_NEAR(srgbDecode(1.0), 1.0, 1e-15);
    EXPECT_EQ(srgbEncode(1e-300), 12.92 * 1e-300) << "the linear segment reaches down to 0";
    // The two pieces meet (to 1e-7: the standard's constants are rounded).
    const double u = 0.0031308, e = 0.04045;
    EXPECT_NEAR(srgbEncode(std::nextafter(u, 1.0)), 12.92 * u, 1e-7);
    EXPECT_NEAR(srgbDecode(std::nextafter(e, 1.0)), e / 12.92, 1e-7);
    for (int k = 0; k <= 255; ++k) {
        const double code = k / 255.0;
        EXPECT_NEAR(srgbEncode(srgbDecode(code)), code, 1e-12)
            << "8-bit code " << k << ": decoding and encoding must undo each other";
    }
}

// Guards against: the sRGB curve taken as a pure 2.2 power, which is far off near black, where
// the standard has its straight segment: 12.92 u, not u^(1/2.2).
TEST(Extremes, Task4_LinearSegmentNearBlack) {
    for (double u : {1e-6, 1e-4, 0.001, 0.003})
        EXPECT_NEAR(srgbEncode(u), 12.92 * u, 1e-15)
            << "u = " << u << ": below 0.0031308 the curve is the straight 12.92 u; a pure 2.2 "
            << "power gives " << std::pow(u, 1 / 2.2) << " (§28.12)";
}

// ---------------------------------------------------------------- Task 28.5

// Guards against: NaN from the grey's own colour (no direction to move in), and colours whose
// luminance is itself outside [0, 1]: too bright is white, below black is black.
TEST(Extremes, Task5_OutOfGamutColours) {
    EXPECT_EQ(desaturateToGamut(RGB(0.0)), RGB(0.0)) << "black stays black";
    EXPECT_TRUE(near(desaturateToGamut(RGB(0.4)), RGB(0.4), 1e-12)) << "a grey stays put";
    EXPECT_TRUE(near(desaturateToGamut(RGB(2, 2, 2)), RGB(1), 1e-12))
        << "Y = 2 is brighter than the screen: white";
    EXPECT_TRUE(near(desaturateToGamut(RGB(3, 0.9, 0.5)), RGB(1), 1e-12))
        << "Y above 1: white, the brightest grey";
    EXPECT_TRUE(near(desaturateToGamut(RGB(-0.5, -0.2, -0.1)), RGB(0.0), 1e-12))
        << "Y below 0: black";
    // Monochromatic 520 nm light at Y = 0.3: negative red, desaturated to Y = 0.3 in gamut.
    const cg::ColourMatchingFunctions& cmf = cg::cie1931();
    const XYZ g =
        XYZ(cmf.xBar.at(520), cmf.yBar.at(520), cmf.zBar.at(520)) * (0.3 / cmf.yBar.at(520));
    const RGB rgb = lcmsLinearSrgb().fromXYZ(g);
    ASSERT_LT(rgb.r, 0.0);
    const RGB mapped = desaturateToGamut(rgb), clipped = clipToGamut(rgb);
    EXPECT_TRUE(inSrgbGamut(mapped));
    EXPECT_NEAR(lcmsLinearSrgb().toXYZ(mapped).y, 0.3, 1e-6)
        << "desaturating keeps Y = 0.3 (§28.8.2)";
    EXPECT_GT(lcmsLinearSrgb().toXYZ(clipped).y, 0.3 + 0.01)
        << "clipping the negative red to 0 adds light: that is why desaturating is offered";
}

// ---------------------------------------------------------------- Task 28.6

// Guards against: L* without its linear segment (116 (Y/Yw)^(1/3) - 16 all the way down goes
// negative below Y/Yw = 0.0026); f must meet at (6/29)^3 with no jump; black is (0, 0, 0).
TEST(Extremes, Task6_LinearSegmentNearBlack) {
    const XYZ w = kD65WhiteXYZ;
    EXPECT_NEAR(xyzToLab(0.001 * w, w).L, 0.001 * 24389.0 / 27, 1e-9)
        << "Y / Yw = 0.001 is on the linear segment: L* = (29/3)^3 Y / Yw = 0.9033; without the "
           "segment, 116 (0.001)^(1/3) - 16 = -4.4 (§28.9)";
    const Lab black = xyzToLab(XYZ(0.0), w);
    EXPECT_NEAR(black.L, 0.0, 1e-12) << "black is L* = 0 on the linear segment";
    EXPECT_NEAR(black.a, 0.0, 1e-12);
    EXPECT_NEAR(black.b, 0.0, 1e-12);
    const Lab white = xyzToLab(w, w);
    EXPECT_TRUE(near(white, Lab{100, 0, 0}, 1e-12)) << "the white is (100, 0, 0)";
    const double knee = std::pow(6.0 / 29, 3);
    EXPECT_NEAR(xyzToLab(std::nextafter(knee, 1.0) * w, w).L,
                xyzToLab(std::nextafter(knee, 0.0) * w, w).L, 1e-9)
        << "the two pieces of f meet at (6/29)^3 = 0.008856";
    for (double y : {1e-9, 1e-6, 0.005, 0.05})
        EXPECT_TRUE(near(labToXYZ(xyzToLab(y * w, w), w), y * w, 1e-14))
            << "Y / Yw = " << y << ": there and back near black";
}

// ---------------------------------------------------------------- Task 28.7

// Guards against: 0 / 0 for greys (chroma 0) and black (v = 0), a hue of exactly 360, and hues
// outside [0, 360) given to the inverse.
TEST(Extremes, Task7_GreysAndHueWrapAround) {
    for (double g : {0.0, 0.3, 1.0}) {
        const HSV hsv = rgbToHsv(RGB(g));
        EXPECT_EQ(hsv.h, 0.0) << "grey " << g << ": no hue; the convention is 0, never NaN";
        EXPECT_EQ(hsv.s, 0.0) << "grey " << g << ": saturation 0";
        EXPECT_EQ(hsv.v, g);
        const HLS hls = rgbToHls(RGB(g));
        EXPECT_EQ(hls.h, 0.0);
        EXPECT_EQ(hls.s, 0.0) << "grey " << g << " (white included): HLS saturation 0, no 0/0";
        EXPECT_EQ(hls.l, g);
    }
    const HSV nearRed = rgbToHsv(RGB(1, 0, 1e-9));
    EXPECT_LT(nearRed.h, 360.0) << "a hue just below 360 stays below 360";
    EXPECT_GT(nearRed.h, 359.0);
    EXPECT_TRUE(near(hsvToRgb({360, 1, 1}), RGB(1, 0, 0), 1e-12)) << "hue 360 is red";
    EXPECT_TRUE(near(hsvToRgb({-120, 1, 1}), RGB(0, 0, 1), 1e-12)) << "hue -120 is 240, blue";
    EXPECT_TRUE(near(hsvToRgb({720 + 120, 1, 1}), RGB(0, 1, 0), 1e-12)) << "hue 840 is 120";
    EXPECT_TRUE(near(hlsToRgb({-60, 0.5, 1}), RGB(1, 0, 1), 1e-12)) << "hue -60 is 300";
}

// ---------------------------------------------------------------- Task 28.8

// Guards against: endpoints that drift (t = 0 must give a, t = 1 b), and a hue that wraps the
// long way across red: 350 to 10 degrees passes 0, not 180.
TEST(Extremes, Task8_EndpointsAndTheWrapAcrossRed) {
    for (const SpaceInfo& s : kSpaces)
        for (const RampPair& p : kRampPairs) {
            EXPECT_TRUE(near(interpolate(p.from, p.to, 0, s.space), p.from, 1e-9))
                << s.what << ": t = 0 gives the first colour";
            EXPECT_TRUE(near(interpolate(p.from, p.to, 1, s.space), p.to, 1e-9))
                << s.what << ": t = 1 gives the second";
        }
    auto linearOf = [](double h) {
        const RGB e = hsvToRgb({h, 1, 1});
        return RGB(srgbDecode(e.r), srgbDecode(e.g), srgbDecode(e.b));
    };
    const RGB mid = interpolate(linearOf(350), linearOf(10), 0.5, Space::Hsv);
    EXPECT_TRUE(near(mid, RGB(1, 0, 0), 1e-9))
        << "hue 350 to hue 10: halfway is 0, red, the short way across 0; the long way gives "
           "cyan (hue 180): wrap the hue difference into [-180, 180] (§28.18)";
}

// ---------------------------------------------------------------- bad input

TEST(BadInput, Task1_IlluminantWithNoLight) {
    const cg::ColourMatchingFunctions cmf = cg::cie1931(grid5nm());
    const cg::Spectrum r = cg::constantSpectrum(grid5nm(), 0.5);
    expectRefused([&] { objectXYZ(r, cg::constantSpectrum(grid5nm(), 0), cmf); }, "luminance",
                  "a dark illuminant: k = 1 / 0");
    const cg::Spectrum infrared(cg::wavelengthGrid(900, 1000, 10), std::vector<double>(11, 1.0));
    expectRefused([&] { objectXYZ(r, infrared, cmf); }, "luminance",
                  "an illuminant the observer cannot see (900-1000 nm)");
}

TEST(BadInput, Task3_PrimariesThatSpanNothing) {
    expectRefused(
        [] {
            rgbToXYZMatrix({0.2, 0.2}, {0.4, 0.4}, {0.6, 0.6}, kD65White);
        },
        "collinear primaries");
    expectRefused(
        [] {
            rgbToXYZMatrix(kSrgbRed, {0.3, 0.0}, kSrgbBlue, kD65White);
        },
        "a primary with y = 0");
    expectRefused(
        [] {
            rgbToXYZMatrix(kSrgbRed, kSrgbGreen, kSrgbBlue, {0.3, kNaN});
        },
        "a white with y NaN");
}

TEST(BadInput, Task6_WhiteWithoutLight) {
    expectRefused([] { xyzToLab(XYZ(0.5), XYZ(0.0)); }, "white", "a white of (0, 0, 0)");
    expectRefused([] { xyzToLab(XYZ(0.5), XYZ(1, 0, 1)); }, "white", "a white with Y = 0");
    expectRefused([] { labToXYZ({50, 0, 0}, XYZ(-1, 1, 1)); }, "white", "a negative white");
}

TEST(BadInput, Task8_TNotANumber) {
    for (double t : {kNaN, kInf, -kInf})
        for (const SpaceInfo& s : kSpaces)
            expectRefused([&] { interpolate(RGB(0), RGB(1), t, s.space); },
                          std::string(s.what) + " with t = " + std::to_string(t));
}
