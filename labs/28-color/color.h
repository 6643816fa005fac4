// Lab 28-color: from spectra to the colours on a screen (book chapter 28, §28.2, §28.8-28.18).
//
// A spectrum's CIE XYZ (the 1931 observer, from the framework's tables, cg/spectrum.h), its
// chromaticity, the matrix from XYZ to linear sRGB, sRGB's encoding, what to do with a colour
// the screen cannot show, CIE L*a*b* and its colour difference, HSV and HLS, and interpolation
// between two colours in four of these spaces. You write them in color.cpp; the given driver
// draws the chromaticity diagram and the ramps with them.
//
// Conventions (every test depends on them):
//   - XYZ is relative: Y = 1 is the white of the illuminant (a perfect white reflector under
//     it), not 100 as CIE 15's tables print it;
//   - linear sRGB is the screen's light, (1, 1, 1) its white, D65; encoded sRGB is what goes in
//     a PNG file, each channel in [0, 1] (not 0-255);
//   - hue is in degrees, [0, 360), 0 red, 120 green, 240 blue.
//
// This header is given: read it, don't edit it.
#pragma once
#include "cg/error.h"
#include "cg/spectrum.h"
#include "cg/todo.h" // CG_TODO, in the starter
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace color {

using XYZ = glm::dvec3; // CIE 1931 X, Y, Z; Y = 1 for the illuminant's white
using RGB = glm::dvec3; // r, g, b: linear sRGB, or encoded sRGB where a name says so

struct Chromaticity {
    double x, y; // x = X / (X + Y + Z), y = Y / (X + Y + Z)
};
struct Lab {
    double L, a, b; // CIE 1976 L*a*b*: L* 0 (black) to 100 (the white)
};
struct HSV {
    double h, s, v; // hue in degrees [0, 360), saturation and value in [0, 1]
};
struct HLS {
    double h, l, s; // hue in degrees [0, 360), lightness and saturation in [0, 1]
};

// sRGB (IEC 61966-2-1): its primaries and its white, D65 rounded to four decimals.
constexpr Chromaticity kSrgbRed{0.64, 0.33}, kSrgbGreen{0.30, 0.60}, kSrgbBlue{0.15, 0.06};
constexpr Chromaticity kD65White{0.3127, 0.3290};
// D65's XYZ with Y = 1, from that chromaticity: the white of L*a*b* in this lab.
constexpr XYZ kD65WhiteXYZ{0.3127 / 0.3290, 1.0, (1 - 0.3127 - 0.3290) / 0.3290};

// Task 28.1 (§28.2, §28.8.1): the XYZ of light with spectral power `power`:
//     X = Σ P(λ) x̄(λ) Δλ,  Y = Σ P(λ) ȳ(λ) Δλ,  Z = Σ P(λ) z̄(λ) Δλ
// over the observer's grid (resample the spectrum onto it first; cg::integrate does the sum).
XYZ lightXYZ(const cg::Spectrum& power, const cg::ColourMatchingFunctions& observer);

// Task 28.1 (§28.8.1): the XYZ of a surface with reflectance R(λ) lit by `illuminant` S(λ),
// scaled so that a perfect white reflector (R = 1) has Y = 1:
//     X = k Σ S(λ) R(λ) x̄(λ) Δλ, ...,  k = 1 / Σ S(λ) ȳ(λ) Δλ.
// Throws cg::InputError when the illuminant has no luminance (Σ S ȳ Δλ is not > 0).
XYZ objectXYZ(const cg::Spectrum& reflectance, const cg::Spectrum& illuminant,
              const cg::ColourMatchingFunctions& observer);

// Task 28.2 (§28.8.1): the chromaticity x = X / (X + Y + Z), y = Y / (X + Y + Z). Black (and
// anything whose X + Y + Z is not > 0) has no chromaticity; the convention here: kD65White, the
// chromaticity of sRGB's greys, so black sits with them. Never NaN.
Chromaticity chromaticity(const XYZ& c);
// Task 28.2: the XYZ with chromaticity (x, y) and luminance Y: X = x Y / y, Z = (1 - x - y) Y / y.
// When y is not > 0 there is no such colour with Y > 0: the convention, (0, 0, 0).
XYZ fromChromaticity(Chromaticity xy, double Y);

// Task 28.3 (§28.13.1, §28.11): the matrix M with M (r, g, b) = XYZ for the RGB space with these
// primaries and white: its columns are the primaries' XYZ (from their chromaticities), each
// scaled so that M (1, 1, 1) is the white's XYZ with Y = 1. Throws cg::InputError when the
// primaries do not span a plane through three directions (collinear chromaticities) or a
// chromaticity has y not > 0.
glm::dmat3 rgbToXYZMatrix(Chromaticity red, Chromaticity green, Chromaticity blue,
                          Chromaticity white);
// Task 28.3: linear sRGB to XYZ (that matrix for sRGB's primaries and white), and back (its
// inverse). A colour the screen cannot show comes back with a channel below 0 or above 1.
XYZ linearSrgbToXYZ(const RGB& linear);
RGB xyzToLinearSrgb(const XYZ& c);

// Task 28.4 (§28.12): sRGB's encoding of one linear channel u in [0, 1]:
//     12.92 u for u <= 0.0031308, 1.055 u^(1/2.4) - 0.055 above;
// and its decoding, the inverse: e / 12.92 for e <= 0.04045, ((e + 0.055) / 1.055)^2.4 above.
// Both clamp their input to [0, 1] first (the curve is defined there); NaN gives 0.
double srgbEncode(double linear);
double srgbDecode(double encoded);

// Task 28.5 (§28.8.2): whether a linear sRGB colour is inside the screen's gamut, every channel
// in [0, 1] (to 1e-12).
bool inSrgbGamut(const RGB& linear);
// Task 28.5: two ways into the gamut. clipToGamut clamps each channel to [0, 1] (hue and
// luminance move). desaturateToGamut keeps the luminance Y (sRGB's Y row of Task 28.3, with Y
// clamped to [0, 1]) and moves the colour straight toward the grey (Y, Y, Y) just far enough:
// grey + t (colour - grey) with the largest t in [0, 1] that puts every channel in [0, 1].
RGB clipToGamut(const RGB& linear);
RGB desaturateToGamut(const RGB& linear);

// Task 28.6 (§28.9): CIE 1976 L*a*b* of c relative to the white `white` (both XYZ):
//     L* = 116 f(Y / Yw) - 16,  a* = 500 (f(X / Xw) - f(Y / Yw)),  b* = 200 (f(Y / Yw) - f(Z /
//     Zw)), f(t) = t^(1/3) for t > (6/29)^3, t / (3 (6/29)^2) + 4/29 below (the linear segment).
// Throws cg::InputError unless every component of the white is > 0.
Lab xyzToLab(const XYZ& c, const XYZ& white);
// Task 28.6: the inverse, with f's inverse: t^3 above 6/29, 3 (6/29)^2 (t - 4/29) below.
XYZ labToXYZ(const Lab& lab, const XYZ& white);
// Task 28.6: the CIE 1976 colour difference ΔE*ab, the distance in L*a*b*.
double deltaE76(const Lab& p, const Lab& q);

// Task 28.7 (§28.17): HSV and HLS of an RGB colour with channels in [0, 1] (encoded sRGB, as a
// colour picker shows it), and back. Greys have no hue: the convention, h = 0 and s = 0.
HSV rgbToHsv(const RGB& rgb);
RGB hsvToRgb(const HSV& hsv); // any h (taken mod 360); s, v clamped to [0, 1]
HLS rgbToHls(const RGB& rgb);
RGB hlsToRgb(const HLS& hls); // any h (taken mod 360); l, s clamped to [0, 1]

// Task 28.8 (§28.18): the colour a fraction t of the way from a to b (linear sRGB, in gamut),
// interpolated in one of four spaces and returned as linear sRGB:
//   LinearRgb:   (1 - t) a + t b, the mix of the two lights;
//   EncodedSrgb: the mix of the encoded values (Task 28.4), decoded;
//   Lab:         the mix in L*a*b* relative to kD65WhiteXYZ (Tasks 28.3, 28.6);
//   Hsv:         the mix in HSV of the encoded values (Task 28.7), hue the short way round the
//                circle (from 350 to 10 through 0; a difference of exactly 180 goes up), a
//                grey's hue (s = 0) taken from the other colour.
// t = 0 gives a and t = 1 gives b (to rounding). Throws cg::InputError when t is not finite.
enum class Space { LinearRgb, EncodedSrgb, Lab, Hsv };
RGB interpolate(const RGB& a, const RGB& b, double t, Space space);

} // namespace color
