// Lab 29-light-transport: the scene of the whole lab (given: read it, don't edit it).
//
// The inside of a hollow sphere of radius R, seen from inside. Its wall scatters light: a
// Lambertian part of albedo rho_d and a perfect mirror of albedo rho_s (rho_d + rho_s < 1, the
// rest is absorbed). A cap of the wall, the points with z >= capZ R, also emits radiance Le in
// every direction; capZ = -1 makes the whole wall glow, capZ = 1 leaves only the north pole (an
// area of 0: no light at all). Nothing else is in the sphere, so every ray from a point inside
// meets the wall exactly once, and every point of the wall sees every other.
//
// That is what makes the scene's rendering equation solvable by hand (Task 29.2), and it is
// still a real scene: the tracer of Task 29.4 follows rays through it as through any other.
#pragma once
#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>

namespace lt {

constexpr double kPi = 3.14159265358979323846;

struct SphereScene {
    double radiusM = 1.0;          // R, metres
    double emittedRadiance = 1.0;  // Le on the cap, W/(m^2 sr)
    double capZ = 0.5;             // the cap is z >= capZ R; in [-1, 1]
    double diffuseAlbedo = 0.5;    // rho_d, the Lambertian part
    double specularAlbedo = 0.0;   // rho_s, the mirror's part
    double albedo() const { return diffuseAlbedo + specularAlbedo; } // what one bounce keeps
};

// The emitted radiance Le at a point y of the wall: Le on the cap, 0 elsewhere.
inline double emitted(const SphereScene& s, const glm::dvec3& y) {
    return y.z >= s.capZ * s.radiusM ? s.emittedRadiance : 0.0;
}

// The fraction of the wall's area that emits: the cap z >= capZ R of a sphere has the area
// 2 pi R^2 (1 - capZ) (Archimedes: equal slices of z, equal areas), out of 4 pi R^2.
inline double capFraction(const SphereScene& s) {
    return (1.0 - std::clamp(s.capZ, -1.0, 1.0)) / 2.0;
}

// The wall's inward unit normal at a point y of it.
inline glm::dvec3 inwardNormal(const glm::dvec3& y) {
    return -glm::normalize(y);
}

// Where the ray from `origin` (inside the sphere or on its wall) along the unit vector `d`
// meets the wall: the larger root t of |o + t d|^2 = R^2, t = -b + sqrt(b^2 - c) with b = o.d
// and c = |o|^2 - R^2 <= 0. A path may bounce thousands of times, so rounding must not carry
// it off the wall: the hit is put back on the sphere (scaled to length R), an error of a few
// ulps per bounce instead of a drift that grows with every one.
inline glm::dvec3 wallHit(const SphereScene& s, const glm::dvec3& origin, const glm::dvec3& d) {
    const double b = glm::dot(origin, d);
    const double c = std::min(0.0, glm::dot(origin, origin) - s.radiusM * s.radiusM);
    const double t = -b + std::sqrt(b * b - c);
    return s.radiusM * glm::normalize(origin + t * d);
}

// A direction about the unit normal n with the density cos(theta) / pi per steradian (theta
// from n), from two uniform numbers in [0, 1): a point of the unit disk of radius sqrt(u1) at
// angle 2 pi u2, raised onto the hemisphere (lab 30, Task 30.3).
inline glm::dvec3 cosineDirection(const glm::dvec3& n, double u1, double u2) {
    const glm::dvec3 helper = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 tangent = glm::normalize(glm::cross(helper, n));
    const glm::dvec3 bitangent = glm::cross(n, tangent);
    const double radius = std::sqrt(u1), angle = 2.0 * kPi * u2;
    const double lift = std::sqrt(std::max(0.0, 1.0 - u1));
    return glm::normalize(radius * std::cos(angle) * tangent + radius * std::sin(angle) * bitangent +
                          lift * n);
}

// That density at the unit direction w: cos(theta) / pi above the surface, 0 below.
inline double cosineDensity(const glm::dvec3& n, const glm::dvec3& w) {
    return std::max(0.0, glm::dot(n, w)) / kPi;
}

} // namespace lt
