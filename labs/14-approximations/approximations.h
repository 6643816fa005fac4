// Lab 14-approximations: the standard approximations a renderer lives by (book chapter 14,
// §14.3, §14.9-14.11).
//
// A buffer stores each value in a fixed number of bits, and the format decides what is kept:
// 8-bit unorm keeps 256 evenly spaced codes in [0, 1] and clips the rest; IEEE half keeps
// about three decimal digits from 6e-8 to 65504 (§14.3.1-14.3.3). A surface scatters light by
// a BSDF: here Lambertian plus the normalized Blinn-Phong lobe, whose (s + 8) / (8 pi) keeps a
// highlight's energy as it sharpens (§14.9.1-14.9.3). A pixel partly covered by two surfaces
// combines their coverage and blends their colours (§14.10-14.10.2). And three lights that
// renderers treat as different, omni, spot and directional, are one model: a point light in
// homogeneous coordinates, at infinity when w = 0, with a cone (§14.11.6-14.11.9).
//
// Conventions (every test depends on them):
//   - colours are linear RGB (W, W/m^2 or W/(m^2 sr) per channel as said), glm::dvec3;
//   - directions are unit vectors pointing away from the surface point: n the normal, wi
//     towards the light, wo towards the eye;
//   - premultiplied RGBA: (r a, g a, b a, a), alpha in [0, 1].
//
// This header is given: read it, don't edit it. You write the functions in approximations.cpp.
#pragma once
#include "cg/error.h"
#include "cg/todo.h" // CG_TODO, in the starter
#include <cstdint>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <vector>

namespace approx {

using Colour = glm::dvec3;

// ---------------------------------------------------------------- 14.1 fixed point

// Task 14.1 (§14.3.1, §14.3.3): an 8-bit unsigned normalized value: code k stands for k / 255.
// Encoding clamps to [0, 1] first (a NaN encodes as 0), then rounds v * 255 to the nearest code
// (halves away from zero, as std::round does), so a value at most 1/510 from k / 255 gets
// code k.
std::uint8_t encodeUnorm8(float value);
// Code k back to k / 255 (as a float).
float decodeUnorm8(std::uint8_t code);

// ---------------------------------------------------------------- 14.2 floating point

// Task 14.2 (§14.3.2, §14.3.3): IEEE 754 binary16 ("half"): 1 sign bit, 5 exponent bits
// (bias 15), 10 fraction bits. Exponent field 1-30: (-1)^s 2^(e - 15) (1 + f / 1024);
// field 0: (-1)^s 2^-14 (f / 1024), the denormals down to 2^-24; field 31: infinity (f = 0)
// or NaN.
// Encoding a float rounds to the nearest half, ties to the even fraction; a magnitude that
// rounds past the largest half, 65504, is infinity (65520 and up), never a wrapped or clamped
// value; one below 2^-14 becomes a denormal (never flushed to 0 while it is at least 2^-25,
// exclusive); the sign is kept (-0 too); any NaN becomes the quiet NaN 0x7e00 with its sign.
std::uint16_t encodeHalf(float value);
// Every one of the 65536 bit patterns back to the float it stands for (a float holds every
// half exactly); NaN patterns give a NaN.
float decodeHalf(std::uint16_t bits);

// ---------------------------------------------------------------- 14.3 normalized Blinn-Phong

struct Material {
    Colour lambertian{0.5}; // k_L: the diffuse reflectance, in [0, 1] per channel
    Colour glossy{0.0};     // k_G: the glossy reflectance, in [0, 1] per channel
    double smoothness = 32; // s >= 0: the Blinn-Phong exponent; larger is a sharper highlight
};

// Task 14.3 (§14.9.1-14.9.3): the BSDF of Lambertian plus normalized Blinn-Phong,
//     f(wi, wo) = k_L / pi + k_G (s + 8) / (8 pi) max(0, n . h)^s,  h = (wi + wo) / |wi + wo|,
// in 1/sr. 0 when wi or wo is below the surface (n . wi <= 0 or n . wo <= 0). max(0, n . h)^0
// is 1 (s = 0 is the widest lobe).
Colour blinnPhong(const Material& m, const glm::dvec3& n, const glm::dvec3& wi,
                  const glm::dvec3& wo);

// ---------------------------------------------------------------- 14.4 coverage and blending

// Task 14.4 (§14.10.2): the coverage of a pixel by two surfaces whose coverages a and b are
// uncorrelated (each covers the same fraction of what the other leaves): 1 - (1 - a)(1 - b).
// Never past 1 for a, b in [0, 1], however many are combined.
double combineCoverage(double a, double b);

struct Rgba {
    double r = 0, g = 0, b = 0, a = 0;
};

// Task 14.4 (§14.10.1): a surface of colour `front` covering `alpha` of the pixel, blended over
// what is behind it: alpha front + (1 - alpha) back (straight colours, not premultiplied).
Colour blend(const Colour& front, double alpha, const Colour& back);

// Task 14.4 (§14.10.2): the same with premultiplied colours, front over back:
// front + (1 - front.a) back, every channel alike (alpha too), so alpha is combineCoverage's.
Rgba over(const Rgba& front, const Rgba& back);

// ---------------------------------------------------------------- 14.5 the unified point light

// §14.11.9: omni, spot and directional lights as one. position is homogeneous: w > 0 is a point
// at (x, y, z) / w (omni or spot), w = 0 a light at infinity in the direction (x, y, z) from
// the scene (directional). A spot lights only the directions within its cone: the angle between
// the direction from the light to the point and `axis` at most halfAngleDegrees (a point on the
// cone's edge is lit). An omni light is a spot whose cone is every direction (180 degrees).
struct PointLight {
    glm::dvec4 position{0.0, 1.0, 0.0, 1.0};
    Colour power{1.0}; // w > 0: the light's power if it shone in every direction, W; w = 0:
                       // the irradiance on a surface facing it, W/m^2
    glm::dvec3 axis{0.0, -1.0, 0.0}; // unit: the direction the cone points (w > 0 only)
    double halfAngleDegrees = 180;   // the cone's half-angle, in (0, 180] DEGREES; 180: omni
};

// What a light sends to one point X: the direction towards it, and its biradiance, the
// irradiance on a surface at X facing the light (W/m^2): power / (4 pi r^2) within the cone and
// 0 outside it for a light at distance r, `power` itself for a directional light.
struct Incident {
    glm::dvec3 wi{0.0};     // unit, from X towards the light
    Colour biradiance{0.0}; // W/m^2
    double distance = 0;    // r, m; infinity for a directional light
};

// Task 14.5 (§14.11.6-14.11.9): the light's incident direction and biradiance at X. A light
// exactly at X (r = 0) sends nothing: wi = (0, 0, 0), biradiance 0, distance 0. A point
// outside a spot's cone gets the true wi and distance, and biradiance 0.
Incident illuminate(const PointLight& light, const glm::dvec3& X);

// ---------------------------------------------------------------- 14.6 shading

// Task 14.6 (§14.9.1, §14.11.2): the radiance leaving X towards wo, lit directly by the lights
// (no shadows, no light from other surfaces): the sum over the lights of
//     f(wi, wo) biradiance max(0, n . wi),   W/(m^2 sr).
Colour shade(const Material& m, const std::vector<PointLight>& lights, const glm::dvec3& X,
             const glm::dvec3& n, const glm::dvec3& wo);

} // namespace approx
