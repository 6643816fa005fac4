// Lab 01-first-light: what the tests share: the closed forms the answers are held to (a point
// lamp's irradiance, a disk lamp's), LittleCMS 2's sRGB curve for the display codes, and hints.
#pragma once
#include "cg/spectrum.h"
#include "cg/testing.h"
#include "first_light.h"
#include "table.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <lcms2.h>
#include <numbers>

namespace ftest {

constexpr double kPi = std::numbers::pi;
const glm::dvec3 kUp{0.0, 1.0, 0.0};

// A point lamp of power P at height h over a horizontal plane, at horizontal distance ρ:
// d^2 = h^2 + ρ^2, cos θ = h / d, E = P h / (4π d^3) (§1.3, §1.13.1), written without vectors.
inline double pointLampE(double powerW, double hM, double rhoM) {
    const double d = std::hypot(hM, rhoM);
    return powerW * hM / (4 * kPi * d * d * d);
}

// A downward disk (radius R, radiance L) at height h over a horizontal plane, at horizontal
// distance ρ from under its centre: the configuration factor of a point to a parallel disk,
// E = (π L / 2) (1 - (h^2 + ρ^2 - R^2) / sqrt((h^2 + ρ^2 + R^2)^2 - 4 R^2 ρ^2)).
inline double diskE(double radiance, double radiusM, double hM, double rhoM) {
    const double h2 = hM * hM, r2 = radiusM * radiusM, p2 = rhoM * rhoM;
    return kPi * radiance / 2 *
           (1 - (h2 + p2 - r2) / std::sqrt((h2 + p2 + r2) * (h2 + p2 + r2) - 4 * r2 * p2));
}

// sRGB's curve as LittleCMS's cmsCreate_sRGBProfile builds it: parametric type 4 with
// g = 2.4, a = 1/1.055, b = 0.055/1.055, c = 1/12.92, d = 0.04045 (the decoding); the encoding
// is its reverse.
class LcmsSrgb {
public:
    LcmsSrgb() {
        const cmsFloat64Number p[5] = {2.4, 1 / 1.055, 0.055 / 1.055, 1 / 12.92, 0.04045};
        decode_ = cmsBuildParametricToneCurve(nullptr, 4, p);
        encode_ = cmsReverseToneCurve(decode_);
    }
    ~LcmsSrgb() {
        cmsFreeToneCurve(decode_);
        cmsFreeToneCurve(encode_);
    }
    LcmsSrgb(const LcmsSrgb&) = delete;
    LcmsSrgb& operator=(const LcmsSrgb&) = delete;
    double encode(double v) const { return cmsEvalToneCurveFloat(encode_, float(v)); }
    double decode(double v) const { return cmsEvalToneCurveFloat(decode_, float(v)); }
    int code8(double v) const { return int(std::lround(255 * encode(std::clamp(v, 0.0, 1.0)))); }

private:
    cmsToneCurve *decode_, *encode_;
};
inline const LcmsSrgb& lcms() {
    static const LcmsSrgb c;
    return c;
}

inline double relErr(double got, double want) {
    return std::fabs(got - want) / std::fabs(want);
}

constexpr const char* kLawsHint =
    "E = Φ cos θ / (4π d^2): the lamp's watts spread over a sphere of area 4π d^2 (inverse "
    "square, not 1/d), and a tilted surface catches cos θ = n · (lamp - point) / d of it "
    "(§1.3, §1.13.1)";
constexpr const char* kPhysicalHint =
    "Compare output.png with reference.png. Too bright far from the lamp: 1/d instead of "
    "1/d^2, or the cosine missing (Task 01.1, §1.3); darker or brighter everywhere by one "
    "factor: radiance not ρ E / π (Task 01.2, §1.13.2).";
constexpr const char* kConventionalHint =
    "Compare output.png with reference.png: conventionalShade is albedo × cos θ / (c + l d + "
    "q d^2) (Task 01.4, §1.3); the driver scales it to agree with the physical picture under "
    "the lamp.";

} // namespace ftest
