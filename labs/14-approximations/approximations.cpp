// Lab 14-approximations: your file. Book chapter 14, "Standard Approximations and
// Representations" (§14.3, §14.9-14.11).
//
// Tasks, in order (handouts/14-approximations.md has the details and the pictures):
//   14.1 encodeUnorm8        8-bit fixed point: clamp, round to the nearest of 256 codes
//   14.2 encodeHalf          IEEE half: rounding to nearest even, overflow, denormals
//   14.3 blinnPhong          Lambertian plus the normalized Blinn-Phong lobe
//   14.4 combineCoverage     coverage of two surfaces, blending, premultiplied over
//   14.5 illuminate          omni, spot and directional lights as one point-light model
//   14.6 shade               the radiance the lights reflect towards the eye
//
// Each CG_TODO throws "not implemented" until you replace it with your code.
#include "approximations.h"

#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <limits>

namespace approx {

// Task 14.1 (§14.3.1): clamp (NaN too), then the nearest of the 256 codes.
std::uint8_t encodeUnorm8(float value) {
    CG_TODO("Task 14.1: clamp to [0, 1] (NaN to 0), then round v * 255 to the nearest code");
}

// Task 14.1 (§14.3.1): code k stands for k / 255.
float decodeUnorm8(std::uint8_t code) {
    CG_TODO("Task 14.1: code k stands for k / 255");
}

// Task 14.2 (§14.3.2): take the float's bits apart (std::memcpy), then round its significand to
// 10 fraction bits, or to a multiple of 2^-24 below 2^-14; past 65504 it is infinity.
std::uint16_t encodeHalf(float value) {
    CG_TODO("Task 14.2: sign, exponent and fraction, rounded to nearest even; infinity past 65504; "
            "denormals");
}

// Task 14.2 (§14.3.2): the exponent field picks denormal, normal, or infinity and NaN.
float decodeHalf(std::uint16_t bits) {
    CG_TODO("Task 14.2: denormal, normal, or infinity and NaN, by the exponent field");
}

// Task 14.3 (§14.9.3): k_L / pi plus the glossy lobe around the half vector, scaled by
// (s + 8) / (8 pi); nothing when either direction is below the surface.
Colour blinnPhong(const Material& m, const glm::dvec3& n, const glm::dvec3& wi,
                  const glm::dvec3& wo) {
    CG_TODO("Task 14.3: k_L / pi + k_G (s + 8) / (8 pi) max(0, n . h)^s");
}

// Task 14.4 (§14.10.2): the part each leaves uncovered multiplies.
double combineCoverage(double a, double b) {
    CG_TODO("Task 14.4: 1 - (1 - a)(1 - b)");
}

// Task 14.4 (§14.10.1): interpolate between the back and the front by alpha.
Colour blend(const Colour& front, double alpha, const Colour& back) {
    CG_TODO("Task 14.4: alpha front + (1 - alpha) back");
}

// Task 14.4 (§14.10.2): the back seen through what the front leaves uncovered.
Rgba over(const Rgba& front, const Rgba& back) {
    CG_TODO("Task 14.4: front + (1 - front.a) back, every channel");
}

// Task 14.5 (§14.11.6-14.11.9): w = 0, a direction and no falloff; otherwise the point
// (x, y, z) / w, the inverse square, and the cone (its half-angle is in degrees).
Incident illuminate(const PointLight& light, const glm::dvec3& X) {
    CG_TODO("Task 14.5: the direction towards the light and its biradiance: one model for omni, "
            "spot and directional");
}

// Task 14.6 (§14.11.2): each light's biradiance, times the BSDF, times the cosine at X.
Colour shade(const Material& m, const std::vector<PointLight>& lights, const glm::dvec3& X,
             const glm::dvec3& n, const glm::dvec3& wo) {
    CG_TODO("Task 14.6: the sum over the lights of f(wi, wo) biradiance max(0, n . wi)");
}

} // namespace approx
