// Lab 28-color: your file. Book chapter 28, "Color" (§28.2, §28.8-28.18).
//
// Tasks, in order (handouts/28-color.md has the details and the pictures):
//   28.1 lightXYZ            a spectrum's CIE XYZ, as light and as a lit surface
//   28.2 chromaticity        x and y, and back to XYZ; black's convention
//   28.3 rgbToXYZMatrix      the matrix from primaries and white; XYZ to linear sRGB and back
//   28.4 srgbEncode          sRGB's encoding and decoding
//   28.5 desaturateToGamut   colours the screen cannot show: clip, or desaturate toward grey
//   28.6 xyzToLab            CIE L*a*b* and back, and the colour difference ΔE*ab
//   28.7 rgbToHsv            HSV and HLS, and back
//   28.8 interpolate         ramps between two colours in four spaces
//
// Each CG_TODO throws "not implemented" until you replace it with your code.
#include "color.h"

#include <algorithm>
#include <cmath>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <string>

namespace color {

// Task 28.1 (§28.2, §28.8.1): resample the spectrum onto the observer's grid, then one
// integral per matching function.
XYZ lightXYZ(const cg::Spectrum& power, const cg::ColourMatchingFunctions& observer) {
    const cg::Spectrum p = power.resampled(observer.xBar.grid);
    return {cg::integrate(p, observer.xBar), cg::integrate(p, observer.yBar),
            cg::integrate(p, observer.zBar)};
}

// Task 28.1 (§28.8.1): the light the surface sends back is S(λ) R(λ); divide by the
// illuminant's own Y so that the perfect white has Y = 1.
XYZ objectXYZ(const cg::Spectrum& reflectance, const cg::Spectrum& illuminant,
              const cg::ColourMatchingFunctions& observer) {
    const cg::WavelengthGrid& grid = observer.xBar.grid;
    const cg::Spectrum s = illuminant.resampled(grid);
    const double whiteY = cg::integrate(s, observer.yBar);
    if (!(whiteY > 0))
        throw cg::InputError("objectXYZ: the illuminant has no luminance (its Y is " +
                             std::to_string(whiteY) + "): no white to scale by");
    const cg::Spectrum reflected = cg::product(s, reflectance.resampled(grid));
    return lightXYZ(reflected, observer) / whiteY;
}

// Task 28.2 (§28.8.1): divide by X + Y + Z; black has none, and gets the white's.
Chromaticity chromaticity(const XYZ& c) {
    const double sum = c.x + c.y + c.z;
    if (!(sum > 0)) return kD65White;
    return {c.x / sum, c.y / sum};
}

// Task 28.2: X = x Y / y, Z = (1 - x - y) Y / y; nothing when y is not > 0.
XYZ fromChromaticity(Chromaticity xy, double Y) {
    if (!(xy.y > 0)) return XYZ(0.0);
    return {xy.x * Y / xy.y, Y, (1 - xy.x - xy.y) * Y / xy.y};
}

// Task 28.3 (§28.13.1, §28.11): each primary's XYZ with Y = 1 as a column; solve for the three
// scales that add up to the white; scale the columns.
glm::dmat3 rgbToXYZMatrix(Chromaticity red, Chromaticity green, Chromaticity blue,
                          Chromaticity white) {
    for (const Chromaticity& c : {red, green, blue, white})
        if (!(c.y > 0))
            throw cg::InputError("rgbToXYZMatrix: a chromaticity with y = " + std::to_string(c.y) +
                                 " has no colour of luminance 1");
    const glm::dmat3 primaries(fromChromaticity(red, 1), fromChromaticity(green, 1),
                               fromChromaticity(blue, 1)); // columns
    const double det = glm::determinant(primaries);
    if (!(std::fabs(det) > 1e-12))
        throw cg::InputError("rgbToXYZMatrix: the primaries' chromaticities are collinear: "
                             "they span no gamut");
    const glm::dvec3 scale = glm::inverse(primaries) * fromChromaticity(white, 1);
    return glm::dmat3(primaries[0] * scale.x, primaries[1] * scale.y, primaries[2] * scale.z);
}

// Task 28.3: sRGB's matrix, and its inverse.
XYZ linearSrgbToXYZ(const RGB& linear) {
    static const glm::dmat3 m = rgbToXYZMatrix(kSrgbRed, kSrgbGreen, kSrgbBlue, kD65White);
    return m * linear;
}

RGB xyzToLinearSrgb(const XYZ& c) {
    static const glm::dmat3 m =
        glm::inverse(rgbToXYZMatrix(kSrgbRed, kSrgbGreen, kSrgbBlue, kD65White));
    return m * c;
}

// Task 28.4 (§28.12): a straight segment near black, a 1/2.4 power above.
double srgbEncode(double linear) {
    const double u = std::isnan(linear) ? 0.0 : std::clamp(linear, 0.0, 1.0);
    if (u <= 0.0031308) return 12.92 * u;
    return 1.055 * std::pow(u, 1 / 2.4) - 0.055;
}

double srgbDecode(double encoded) {
    const double e = std::isnan(encoded) ? 0.0 : std::clamp(encoded, 0.0, 1.0);
    if (e <= 0.04045) return e / 12.92;
    return std::pow((e + 0.055) / 1.055, 2.4);
}

// Task 28.5 (§28.8.2): every channel in [0, 1], to 1e-12.
bool inSrgbGamut(const RGB& linear) {
    const double eps = 1e-12;
    for (int i = 0; i < 3; ++i)
        if (!(linear[i] >= -eps && linear[i] <= 1 + eps)) return false;
    return true;
}

// Task 28.5: clamp each channel.
RGB clipToGamut(const RGB& linear) {
    return glm::clamp(linear, 0.0, 1.0);
}

// Task 28.5: the grey of the same Y, and the largest t that keeps each channel of
// grey + t (colour - grey) in [0, 1].
RGB desaturateToGamut(const RGB& linear) {
    const double Y = std::clamp(linearSrgbToXYZ(linear).y, 0.0, 1.0);
    const RGB grey(Y);
    const RGB d = linear - grey;
    double t = 1;
    for (int i = 0; i < 3; ++i) {
        if (d[i] < 0) t = std::min(t, (0 - Y) / d[i]);
        if (d[i] > 0) t = std::min(t, (1 - Y) / d[i]);
    }
    return glm::clamp(grey + std::max(t, 0.0) * d, 0.0, 1.0);
}

// Task 28.6 (§28.9): f of each ratio to the white, then the three differences.
Lab xyzToLab(const XYZ& c, const XYZ& white) {
    if (!(white.x > 0 && white.y > 0 && white.z > 0))
        throw cg::InputError("xyzToLab: the white must have X, Y and Z > 0, not (" +
                             std::to_string(white.x) + ", " + std::to_string(white.y) + ", " +
                             std::to_string(white.z) + ")");
    const double d = 6.0 / 29; // where the cube root meets the linear segment
    auto labF = [d](double t) { return t > d * d * d ? std::cbrt(t) : t / (3 * d * d) + 4.0 / 29; };
    const double fx = labF(c.x / white.x), fy = labF(c.y / white.y), fz = labF(c.z / white.z);
    return {116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)};
}

// Task 28.6: undo the differences, then f's inverse.
XYZ labToXYZ(const Lab& lab, const XYZ& white) {
    if (!(white.x > 0 && white.y > 0 && white.z > 0))
        throw cg::InputError("labToXYZ: the white must have X, Y and Z > 0, not (" +
                             std::to_string(white.x) + ", " + std::to_string(white.y) + ", " +
                             std::to_string(white.z) + ")");
    const double d = 6.0 / 29;
    auto labFInverse = [d](double t) { return t > d ? t * t * t : 3 * d * d * (t - 4.0 / 29); };
    const double fy = (lab.L + 16) / 116;
    const double fx = fy + lab.a / 500, fz = fy - lab.b / 200;
    return {white.x * labFInverse(fx), white.y * labFInverse(fy), white.z * labFInverse(fz)};
}

// Task 28.6: Euclidean distance.
double deltaE76(const Lab& p, const Lab& q) {
    return std::sqrt((p.L - q.L) * (p.L - q.L) + (p.a - q.a) * (p.a - q.a) +
                     (p.b - q.b) * (p.b - q.b));
}

// Task 28.7 (§28.17): value is the largest channel, saturation the chroma over it, hue from
// which channel is largest.
HSV rgbToHsv(const RGB& rgb) {
    const double hi = std::max({rgb.r, rgb.g, rgb.b}), lo = std::min({rgb.r, rgb.g, rgb.b});
    const double chroma = hi - lo;
    if (!(chroma > 0) || !(hi > 0)) return {0, 0, std::max(hi, 0.0)};
    // Which sixth of the hexagon: 0-1 from red toward yellow, 2 green, 4 blue, 6 red again.
    double sixth;
    if (hi == rgb.r)
        sixth = (rgb.g - rgb.b) / chroma;
    else if (hi == rgb.g)
        sixth = 2 + (rgb.b - rgb.r) / chroma;
    else
        sixth = 4 + (rgb.r - rgb.g) / chroma;
    double h = 60 * sixth;
    if (h < 0) h += 360;
    return {h >= 360 ? h - 360 : h, chroma / hi, hi};
}

// Task 28.7: the hexagon's colour of that hue, scaled and lifted.
RGB hsvToRgb(const HSV& hsv) {
    const double s = std::clamp(hsv.s, 0.0, 1.0), v = std::clamp(hsv.v, 0.0, 1.0);
    const double chroma = v * s;
    double h = std::isfinite(hsv.h) ? std::fmod(hsv.h, 360.0) : 0.0;
    if (h < 0) h += 360;
    // Each channel falls from v to v - chroma and back around the hexagon: red is full from
    // 300 to 60 degrees, green from 60 to 180, blue from 180 to 300, with 60-degree ramps.
    auto channel = [&](double n) {
        const double k = std::fmod(n + h / 60, 6.0);
        return v - chroma * std::clamp(std::min(k, 4 - k), 0.0, 1.0);
    };
    return {channel(5), channel(3), channel(1)};
}

// Task 28.7: the same hue as HSV; lightness is the mean of the largest and smallest channel,
// saturation the chroma over the most that lightness allows.
HLS rgbToHls(const RGB& rgb) {
    const double hi = std::max({rgb.r, rgb.g, rgb.b}), lo = std::min({rgb.r, rgb.g, rgb.b});
    const double chroma = hi - lo, l = (hi + lo) / 2;
    if (!(chroma > 0)) return {0, l, 0};
    const double s = l <= 0.5 ? chroma / (hi + lo) : chroma / (2 - hi - lo);
    return {rgbToHsv(rgb).h, l, s};
}

// Task 28.7: the chroma that lightness and saturation give, as an HSV colour of the same hue.
RGB hlsToRgb(const HLS& hls) {
    const double l = std::clamp(hls.l, 0.0, 1.0), s = std::clamp(hls.s, 0.0, 1.0);
    const double chroma = (1 - std::fabs(2 * l - 1)) * s;
    const double v = l + chroma / 2;
    return hsvToRgb({hls.h, v > 0 ? chroma / v : 0.0, v});
}

// Task 28.8 (§28.18): into the space, mix there, back to linear sRGB.
RGB interpolate(const RGB& a, const RGB& b, double t, Space space) {
    if (!std::isfinite(t))
        throw cg::InputError("interpolate: t = " + std::to_string(t) + " is not a number");
    switch (space) {
    case Space::LinearRgb:
        return (1 - t) * a + t * b;
    case Space::EncodedSrgb: {
        RGB out;
        for (int i = 0; i < 3; ++i)
            out[i] = srgbDecode((1 - t) * srgbEncode(a[i]) + t * srgbEncode(b[i]));
        return out;
    }
    case Space::Lab: {
        const Lab p = xyzToLab(linearSrgbToXYZ(a), kD65WhiteXYZ);
        const Lab q = xyzToLab(linearSrgbToXYZ(b), kD65WhiteXYZ);
        const Lab m{(1 - t) * p.L + t * q.L, (1 - t) * p.a + t * q.a, (1 - t) * p.b + t * q.b};
        return xyzToLinearSrgb(labToXYZ(m, kD65WhiteXYZ));
    }
    case Space::Hsv: {
        auto encoded = [](const RGB& c) {
            return RGB(srgbEncode(c.r), srgbEncode(c.g), srgbEncode(c.b));
        };
        HSV p = rgbToHsv(encoded(a)), q = rgbToHsv(encoded(b));
        if (p.s == 0) p.h = q.h;
        if (q.s == 0) q.h = p.h;
        double dh = q.h - p.h;
        if (dh > 180) dh -= 360;
        if (dh < -180) dh += 360;
        const RGB e = hsvToRgb({p.h + t * dh, (1 - t) * p.s + t * q.s, (1 - t) * p.v + t * q.v});
        return {srgbDecode(e.r), srgbDecode(e.g), srgbDecode(e.b)};
    }
    }
    throw cg::InputError("interpolate: unknown space");
}

} // namespace color
