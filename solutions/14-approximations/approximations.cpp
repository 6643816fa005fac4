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
    if (!(value > 0.0f)) return 0; // negative, zero or NaN
    if (value >= 1.0f) return 255;
    return std::uint8_t(std::round(value * 255.0f));
}

// Task 14.1 (§14.3.1): code k stands for k / 255.
float decodeUnorm8(std::uint8_t code) {
    return float(code) / 255.0f;
}

// Task 14.2 (§14.3.2): take the float's bits apart (std::memcpy), then round its significand to
// 10 fraction bits, or to a multiple of 2^-24 below 2^-14; past 65504 it is infinity.
std::uint16_t encodeHalf(float value) {
    std::uint32_t f;
    std::memcpy(&f, &value, sizeof f);
    const std::uint32_t sign = (f >> 16) & 0x8000u;
    const std::uint32_t magnitude = f & 0x7fffffffu;
    if (magnitude >= 0x7f800000u) // infinity or NaN
        return std::uint16_t(sign | (magnitude > 0x7f800000u ? 0x7e00u : 0x7c00u));
    if (magnitude >= 0x477ff000u) return std::uint16_t(sign | 0x7c00u); // 65520 and up
    if (magnitude >= 0x38800000u) { // 2^-14 and up: a normal half
        const std::uint32_t exponent = (magnitude >> 23) - 127 + 15;
        const std::uint32_t fraction = magnitude & 0x7fffffu;
        std::uint32_t h = (exponent << 10) | (fraction >> 13);
        const std::uint32_t rest = fraction & 0x1fffu;            // the 13 bits dropped
        if (rest > 0x1000u || (rest == 0x1000u && (h & 1u))) ++h; // a carry may raise e
        return std::uint16_t(sign | h);
    }
    if (magnitude <= 0x33000000u) return std::uint16_t(sign); // 2^-25 and less: rounds to 0
    // A denormal: the value in units of 2^-24, the significand shifted right by 14 to 24.
    const std::uint32_t significand = (magnitude & 0x7fffffu) | 0x800000u;
    const std::uint32_t shift = 126 - (magnitude >> 23);
    std::uint32_t m = significand >> shift;
    const std::uint32_t rest = significand & ((1u << shift) - 1), half = 1u << (shift - 1);
    if (rest > half || (rest == half && (m & 1u))) ++m; // 1024 is 2^-14, the smallest normal
    return std::uint16_t(sign | m);
}

// Task 14.2 (§14.3.2): the exponent field picks denormal, normal, or infinity and NaN.
float decodeHalf(std::uint16_t bits) {
    const bool negative = (bits & 0x8000u) != 0;
    const int exponent = (bits >> 10) & 0x1f;
    const int fraction = bits & 0x3ff;
    float v;
    if (exponent == 0)
        v = std::ldexp(float(fraction), -24);
    else if (exponent == 31)
        v = fraction ? std::numeric_limits<float>::quiet_NaN()
                     : std::numeric_limits<float>::infinity();
    else
        v = std::ldexp(float(1024 + fraction), exponent - 25);
    return negative ? -v : v;
}

// Task 14.3 (§14.9.3): k_L / pi plus the glossy lobe around the half vector, scaled by
// (s + 8) / (8 pi); nothing when either direction is below the surface.
Colour blinnPhong(const Material& m, const glm::dvec3& n, const glm::dvec3& wi,
                  const glm::dvec3& wo) {
    if (glm::dot(n, wi) <= 0 || glm::dot(n, wo) <= 0) return Colour(0.0);
    const double pi = 3.14159265358979323846;
    const glm::dvec3 h = glm::normalize(wi + wo);
    const double lobe =
        (m.smoothness + 8) / (8 * pi) * std::pow(std::max(0.0, glm::dot(n, h)), m.smoothness);
    return m.lambertian / pi + m.glossy * lobe;
}

// Task 14.4 (§14.10.2): the part each leaves uncovered multiplies.
double combineCoverage(double a, double b) {
    return 1 - (1 - a) * (1 - b);
}

// Task 14.4 (§14.10.1): interpolate between the back and the front by alpha.
Colour blend(const Colour& front, double alpha, const Colour& back) {
    return alpha * front + (1 - alpha) * back;
}

// Task 14.4 (§14.10.2): the back seen through what the front leaves uncovered.
Rgba over(const Rgba& front, const Rgba& back) {
    const double k = 1 - front.a;
    return {front.r + k * back.r, front.g + k * back.g, front.b + k * back.b, front.a + k * back.a};
}

// Task 14.5 (§14.11.6-14.11.9): w = 0, a direction and no falloff; otherwise the point
// (x, y, z) / w, the inverse square, and the cone (its half-angle is in degrees).
Incident illuminate(const PointLight& light, const glm::dvec3& X) {
    Incident in;
    if (light.position.w == 0) {
        in.wi = glm::normalize(glm::dvec3(light.position));
        in.biradiance = light.power;
        in.distance = std::numeric_limits<double>::infinity();
        return in;
    }
    const glm::dvec3 toLight = glm::dvec3(light.position) / light.position.w - X;
    const double r = glm::length(toLight);
    if (r == 0) return in;
    in.wi = toLight / r;
    in.distance = r;
    const double pi = 3.14159265358979323846;
    if (light.halfAngleDegrees < 180) { // a spot: compare cosines, the cone's in radians
        const double cosHalfAngle = std::cos(light.halfAngleDegrees * pi / 180);
        if (glm::dot(-in.wi, light.axis) < cosHalfAngle) return in; // outside the cone
    }
    in.biradiance = light.power / (4 * pi * r * r);
    return in;
}

// Task 14.6 (§14.11.2): each light's biradiance, times the BSDF, times the cosine at X.
Colour shade(const Material& m, const std::vector<PointLight>& lights, const glm::dvec3& X,
             const glm::dvec3& n, const glm::dvec3& wo) {
    Colour L(0.0);
    for (const PointLight& light : lights) {
        const Incident in = illuminate(light, X);
        const double cosine = glm::dot(n, in.wi);
        if (cosine <= 0) continue;
        L += blinnPhong(m, n, in.wi, wo) * in.biradiance * cosine;
    }
    return L;
}

} // namespace approx
