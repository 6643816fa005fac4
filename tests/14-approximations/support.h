// Lab 14-approximations: what the tests share: Imath's half (the reference for Task 14.2),
// comparisons, and the scene's pictures as the driver makes them. OpenImageIO's conversions and
// over are in reference_test.cpp alone (its headers are slow to compile).
#pragma once
#include "approximations.h"
#include "cg/testing.h"
#include "scene.h"

#include <Imath/half.h>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <vector>

namespace aptest {

using approx::Colour;
using approx::PointLight;

constexpr double kPi = 3.14159265358979323846;

// ---- the references -----------------------------------------------------------------------

// Imath's half (the type OpenEXR files store): its float constructor rounds to the nearest
// half, ties to even, and overflows to infinity; bits() is the pattern.
inline std::uint16_t imathEncode(float v) {
    return Imath::half(v).bits();
}
inline float imathDecode(std::uint16_t bits) {
    Imath::half h;
    h.setBits(bits);
    return float(h);
}

inline float fromBits(std::uint32_t b) {
    float f;
    std::memcpy(&f, &b, sizeof f);
    return f;
}
inline std::string hex(unsigned v) {
    std::ostringstream s;
    s << "0x" << std::hex << v;
    return s.str();
}

// A deterministic stream of 32-bit words (xorshift), for random floats of every exponent.
struct Words {
    std::uint32_t state;
    std::uint32_t next() {
        state ^= state << 13;
        state ^= state >> 17;
        state ^= state << 5;
        return state;
    }
    double uniform() { return double(next()) / 4294967296.0; }
};

// ---- comparisons --------------------------------------------------------------------------

inline std::string str(const Colour& c) {
    std::ostringstream s;
    s.precision(10);
    s << "(" << c.x << ", " << c.y << ", " << c.z << ")";
    return s.str();
}
inline double largest(const Colour& c) {
    return std::max({std::fabs(c.x), std::fabs(c.y), std::fabs(c.z)});
}
inline bool finite(const Colour& c) {
    return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z);
}
// |got - want| <= tol times max(1, |want|), every channel.
inline ::testing::AssertionResult near(const Colour& got, const Colour& want, double tol = 1e-12) {
    if (finite(got) && largest(got - want) <= tol * std::max(1.0, largest(want)))
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "got " << str(got) << ", want " << str(want);
}

// A unit vector at polar angle theta (radians) from +z, azimuth phi.
inline glm::dvec3 polar(double theta, double phi = 0) {
    return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

// The directional albedo of the BSDF for light leaving along wo: the integral over the
// hemisphere of f(wi, wo) cos(theta_i), by the midpoint rule on 400 x 400 cells of
// (theta, phi).
inline Colour albedo(const approx::Material& m, const glm::dvec3& wo) {
    const int N = 400;
    Colour sum(0.0);
    const glm::dvec3 n(0, 0, 1);
    for (int i = 0; i < N; ++i) {
        const double theta = (i + 0.5) / N * kPi / 2;
        const double weight = std::cos(theta) * std::sin(theta) * (kPi / 2 / N) * (2 * kPi / N);
        for (int j = 0; j < N; ++j)
            sum += approx::blinnPhong(m, n, polar(theta, (j + 0.5) / N * 2 * kPi), wo) * weight;
    }
    return sum;
}

// ---- the scene's pictures, as the driver makes them ---------------------------------------

inline std::vector<PointLight> dataLights(const std::string& name) {
    return approx::readLightsFile(std::string(CG_LAB_DATA_DIR) + "/" + name);
}
// The test pictures are 128 x 96 (the driver's default is 160 x 120).
inline cg::Image lightsPicture(const std::vector<PointLight>& lights, double smoothness = 64,
                               int width = 128, int height = 96) {
    const approx::Scene scene = approx::lightScene(smoothness);
    return approx::renderLights(scene, approx::viewScene(scene, width, height), lights);
}
inline std::vector<PointLight> ofKind(const std::vector<PointLight>& lights,
                                      approx::LightKind kind) {
    std::vector<PointLight> some;
    for (const PointLight& l : lights)
        if (approx::kindOf(l) == kind) some.push_back(l);
    return some;
}

constexpr const char* kPictureHint =
    "Compare output.png with reference.png. Highlights too dim or too wide as s changes: the "
    "(s + 8) / (8 pi) factor or the half vector (Task 14.3, §14.9.3). A spot's pool of light "
    "too wide, too narrow or missing: the cone test, cosines against cosines (Task 14.5, "
    "§14.11.8). The directional light fading with distance, or the omni light not fading: the "
    "falloff 1 / (4 pi r^2) belongs to lights at a finite distance only (§14.11.6-14.11.9). "
    "Light on the far side of the sphere: the cosine max(0, n . wi) (Task 14.6).";

} // namespace aptest
