// Lab 28-color: what the tests share: LittleCMS 2 as the reference for the conversions (its
// RGB profiles, its XYZ, xyY and Lab arithmetic, its parametric tone curves), comparisons,
// and the pictures.
#pragma once
#include "cg/spectrum.h"
#include "cg/testing.h"
#include "color.h"
#include "picture.h"
#include "spectrum_file.h"
#include <cmath>
#include <gtest/gtest.h>
#include <lcms2.h>
#include <sstream>
#include <string>

namespace ctest {

using color::Chromaticity;
using color::HLS;
using color::HSV;
using color::Lab;
using color::RGB;
using color::XYZ;

// ---- LittleCMS ----------------------------------------------------------------------------

inline cmsCIEXYZ toCms(const XYZ& c) {
    return {c.x, c.y, c.z};
}
inline XYZ fromCms(const cmsCIEXYZ& c) {
    return {c.X, c.Y, c.Z};
}

// sRGB's white as LittleCMS takes it: the chromaticity (0.3127, 0.3290) with Y = 1.
inline cmsCIEXYZ srgbWhite() {
    const cmsCIExyY w{0.3127, 0.3290, 1.0};
    cmsCIEXYZ c;
    cmsxyY2XYZ(&c, &w);
    return c;
}

// An RGB profile with sRGB's primaries and white and straight (gamma 1) curves, so that its
// transform to XYZ is the matrix alone. LittleCMS builds the matrix from the primaries and the
// white itself and adapts it to its D50 connection space by Bradford's transform; the tests
// undo that adaptation (cmsAdaptToIlluminant) to get XYZ relative to D65.
class LinearSrgb {
public:
    LinearSrgb() {
        const cmsCIExyY white{0.3127, 0.3290, 1.0};
        const cmsCIExyYTRIPLE primaries{{0.64, 0.33, 1.0}, {0.30, 0.60, 1.0}, {0.15, 0.06, 1.0}};
        cmsToneCurve* linear = cmsBuildGamma(nullptr, 1.0);
        cmsToneCurve* curves[3] = {linear, linear, linear};
        rgb_ = cmsCreateRGBProfile(&white, &primaries, curves);
        cmsFreeToneCurve(linear);
        xyz_ = cmsCreateXYZProfile();
        toXYZ_ = cmsCreateTransform(rgb_, TYPE_RGB_DBL, xyz_, TYPE_XYZ_DBL,
                                    INTENT_RELATIVE_COLORIMETRIC, cmsFLAGS_NOCACHE);
        fromXYZ_ = cmsCreateTransform(xyz_, TYPE_XYZ_DBL, rgb_, TYPE_RGB_DBL,
                                      INTENT_RELATIVE_COLORIMETRIC, cmsFLAGS_NOCACHE);
    }
    ~LinearSrgb() {
        cmsDeleteTransform(toXYZ_);
        cmsDeleteTransform(fromXYZ_);
        cmsCloseProfile(rgb_);
        cmsCloseProfile(xyz_);
    }
    LinearSrgb(const LinearSrgb&) = delete;
    LinearSrgb& operator=(const LinearSrgb&) = delete;

    // Linear sRGB in [0, 1] to XYZ relative to D65 (Y = 1 for white).
    XYZ toXYZ(const RGB& c) const {
        const double in[3] = {c.r, c.g, c.b};
        cmsCIEXYZ d50;
        cmsDoTransform(toXYZ_, in, &d50, 1);
        cmsCIEXYZ d65;
        const cmsCIEXYZ white = srgbWhite();
        cmsAdaptToIlluminant(&d65, cmsD50_XYZ(), &white, &d50);
        return fromCms(d65);
    }
    // XYZ relative to D65 of an in-gamut colour to linear sRGB.
    RGB fromXYZ(const XYZ& c) const {
        const cmsCIEXYZ d65 = toCms(c), white = srgbWhite();
        cmsCIEXYZ d50;
        cmsAdaptToIlluminant(&d50, &white, cmsD50_XYZ(), &d65);
        double out[3];
        cmsDoTransform(fromXYZ_, &d50, out, 1);
        return {out[0], out[1], out[2]};
    }

private:
    cmsHPROFILE rgb_, xyz_;
    cmsHTRANSFORM toXYZ_, fromXYZ_;
};

inline const LinearSrgb& lcmsLinearSrgb() {
    static const LinearSrgb profile;
    return profile;
}

// sRGB's curve as LittleCMS's cmsCreate_sRGBProfile builds it: parametric curve type 4,
// Y = ((a X + b)^g for X >= d, c X below), with g = 2.4, a = 1/1.055, b = 0.055/1.055,
// c = 1/12.92, d = 0.04045: the decoding. The encoding is LittleCMS's reverse of it.
class SrgbCurve {
public:
    SrgbCurve() {
        const cmsFloat64Number p[5] = {2.4, 1 / 1.055, 0.055 / 1.055, 1 / 12.92, 0.04045};
        decode_ = cmsBuildParametricToneCurve(nullptr, 4, p);
        encode_ = cmsReverseToneCurve(decode_);
    }
    ~SrgbCurve() {
        cmsFreeToneCurve(decode_);
        cmsFreeToneCurve(encode_);
    }
    SrgbCurve(const SrgbCurve&) = delete;
    SrgbCurve& operator=(const SrgbCurve&) = delete;
    double decode(double e) const { return cmsEvalToneCurveFloat(decode_, float(e)); }
    double encode(double u) const { return cmsEvalToneCurveFloat(encode_, float(u)); }

private:
    cmsToneCurve *decode_, *encode_;
};

inline const SrgbCurve& lcmsSrgbCurve() {
    static const SrgbCurve curve;
    return curve;
}

inline Lab lcmsLab(const XYZ& c, const XYZ& white) {
    const cmsCIEXYZ w = toCms(white), x = toCms(c);
    cmsCIELab lab;
    cmsXYZ2Lab(&w, &lab, &x);
    return {lab.L, lab.a, lab.b};
}
inline XYZ lcmsXYZ(const Lab& lab, const XYZ& white) {
    const cmsCIEXYZ w = toCms(white);
    const cmsCIELab l{lab.L, lab.a, lab.b};
    cmsCIEXYZ x;
    cmsLab2XYZ(&w, &x, &l);
    return fromCms(x);
}

// ---- comparisons --------------------------------------------------------------------------

inline std::string str(const glm::dvec3& v) {
    std::ostringstream s;
    s.precision(9);
    s << "(" << v.x << ", " << v.y << ", " << v.z << ")";
    return s.str();
}
inline std::string str(const Lab& v) {
    return str(glm::dvec3(v.L, v.a, v.b));
}
inline std::string sci(double v) {
    std::ostringstream s;
    s.precision(3);
    s << v;
    return s.str();
}
inline bool finite(const glm::dvec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
inline double largestDifference(const glm::dvec3& a, const glm::dvec3& b) {
    if (!finite(a) || !finite(b)) return INFINITY;
    return std::max({std::fabs(a.x - b.x), std::fabs(a.y - b.y), std::fabs(a.z - b.z)});
}
inline ::testing::AssertionResult near(const glm::dvec3& got, const glm::dvec3& want, double tol) {
    if (largestDifference(got, want) <= tol) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure()
           << "got " << str(got) << ", want " << str(want) << " (to " << tol << ")";
}
inline ::testing::AssertionResult near(const Lab& got, const Lab& want, double tol) {
    return near(glm::dvec3(got.L, got.a, got.b), glm::dvec3(want.L, want.a, want.b), tol);
}

using cg::testing::expectRefused; // InputError with one line, or "not implemented"

// ---- spectra ------------------------------------------------------------------------------

inline const cg::WavelengthGrid& grid1nm() {
    static const cg::WavelengthGrid g = cg::wavelengthGrid(360, 830, 1);
    return g;
}
// CIE 15's tables are computed at 5 nm over 380-780 nm.
inline const cg::WavelengthGrid& grid5nm() {
    static const cg::WavelengthGrid g = cg::wavelengthGrid(380, 780, 5);
    return g;
}
inline cg::Spectrum dataSpectrum(const std::string& name) {
    return color::readReflectanceFile(std::string(CG_LAB_DATA_DIR) + "/" + name);
}

constexpr const char* kDiagramHint =
    "Compare output.png with reference.png. A horseshoe of the wrong shape, or none: "
    "chromaticity (Task 28.2). Colours in the wrong places (green at the bottom, blue top "
    "left): the matrix or its inverse (Task 28.3). Colours washed out everywhere, or a "
    "triangle of pure colours with grey outside it: desaturateToGamut (Task 28.5).";
constexpr const char* kRampHint =
    "Compare output.png with reference.png, row by row: black to white, red to blue, yellow to "
    "blue, orange to violet. A row that passes through the wrong colours: the space's forward "
    "or inverse conversion (Tasks 28.3, 28.4, 28.6, 28.7); red to blue through green in HSV: "
    "the hue went the long way round the circle (Task 28.8, §28.18).";

} // namespace ctest
