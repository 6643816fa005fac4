// Lab 26-radiometry: solid angle, radiance, irradiance and Fresnel's reflectance (book chapter 26,
// §26.5-26.7).
//
// One scene throughout: a round area light (a disk of radius r, facing straight down, at height
// h above the receiving plane z = 0, emitting the same radiance L in every direction and from
// every point: a Lambertian emitter) and the receiving plane, facing up. Lengths are in metres
// (m), solid angles in steradians (sr), radiance in W/(m^2 sr), irradiance in W/m^2.
//
// Every quantity has a closed form that the tests hold your code to, and each closed form is
// to be written so that it keeps its digits for a light of radius 1e-6 h and of 1e6 h: where a
// formula subtracts two nearly equal numbers, rewrite it so that it does not.
//
// This header is given: read it, don't edit it. You write the functions in radiometry.cpp.
#pragma once
#include "cg/error.h" // cg::InputError, for bad input
#include "cg/rng.h"
#include "cg/stats.h"
#include "cg/todo.h" // CG_TODO, in the starter
#include <cmath>
#include <glm/glm.hpp>

namespace rad {

// The scene's light: a disk centred on the z axis at height heightM, facing -z.
struct DiskLight {
    double radiusM = 1.0;  // disk radius, m
    double heightM = 1.0;  // height of its plane above the receiving plane z = 0, m
    double radiance = 1.0; // the same in every direction and from every point, W/(m^2 sr)
};

// Two unit vectors that make a right-handed orthonormal frame with the unit vector n (given:
// Duff et al., "Building an Orthonormal Basis, Revisited", JCGT 2017).
inline void orthonormalBasis(const glm::dvec3& n, glm::dvec3& b1, glm::dvec3& b2) {
    const double sign = std::copysign(1.0, n.z);
    const double a = -1.0 / (sign + n.z);
    const double b = n.x * n.y * a;
    b1 = glm::dvec3(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x);
    b2 = glm::dvec3(b, sign + n.y * n.y * a, -n.y);
}

// ---------------------------------------------------------------- 26.1 solid angle

// Task 26.1 (§26.6.3, §26.6.4): the solid angle, in sr, of a disk of radius radiusM seen from a
// point on its axis at distance distanceM: the area of the cap it covers on the unit sphere,
// 2 pi (1 - cos theta), theta the angle from the axis to the rim. Accurate to 1e-12 (relative)
// for any radius from 1e-9 to 1e9 times the distance: 1 - cos theta must not be a subtraction.
// A negative radius or a distance <= 0 throws cg::InputError with a message that says "distance"
// or "radius".
double diskSolidAngle(double radiusM, double distanceM);

// Task 26.1 (§26.6.4): the solid angle, in sr, of the spherical triangle that the triangle with
// vertices a, b, c (positions relative to the viewer, m) covers on the unit sphere, by Van
// Oosterom and Strackee's formula: tan(Omega / 2) = |a . (b x c)| / (|a||b||c| + (a . b)|c| +
// (a . c)|b| + (b . c)|a|). Between 0 and 2 pi, whichever way round the vertices go.
double triangleSolidAngle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

// ---------------------------------------------------------------- 26.2 irradiance, closed form

// Task 26.2 (§26.7.2, §26.7.4): the irradiance, in W/m^2, that the light gives the receiving
// plane at the point (offsetM, 0, 0): the integral of L cos(theta) over the solid angle of the
// disk. With x = a^2 + h^2 - r^2 and y = sqrt(((a - r)^2 + h^2) ((a + r)^2 + h^2)) (a the
// offset), it is E = (pi L / 2) (1 - x / y). Accurate to 1e-12 (relative) for tiny and huge
// lights and for points far off the axis, where x / y is a hair below 1.
double diskIrradiance(const DiskLight& light, double offsetM);

// ---------------------------------------------------------------- 26.3 Monte Carlo irradiance

// Task 26.3 (§26.6.5): a density of points on the light, pdfArea in 1/m^2, as a density of the
// directions from the receiver towards them, in 1/sr: the point is distanceM away and the light's
// normal makes the angle whose cosine is cosAtLight with the direction back to the receiver.
double areaToSolidAnglePdf(double pdfArea, double distanceM, double cosAtLight);

// Task 26.3 (§26.7.4): the irradiance at `receiver` (a point of the plane z = 0) from n points
// drawn uniformly by area on the disk, two rng.uniformDouble() each (radius r sqrt(u1), angle
// 2 pi u2). Each sample is L cos(theta_receiver) / p, p the density of its direction in 1/sr.
cg::RunningStats estimateIrradianceArea(const DiskLight& light, const glm::dvec3& receiver, int n,
                                        cg::Rng& rng);

// Task 26.3 (§26.6.4, §26.7.4): the same, from n directions drawn uniformly by solid angle in a
// cone that holds the whole disk, two rng.uniformDouble() each: the cone about the direction
// to the disk's centre (distance D) whose half-angle has sine r / D (it just holds the sphere
// of radius r around the centre), or the whole hemisphere above the receiver when D <= r. With
// t = u1 (1 - cos theta_max): cos theta = 1 - t, phi = 2 pi u2, in the frame orthonormalBasis
// gives the cone's axis. A sample is L cos(theta_receiver) times the cone's solid angle when
// the direction meets the disk, else 0.
cg::RunningStats estimateIrradianceSolidAngle(const DiskLight& light, const glm::dvec3& receiver,
                                              int n, cg::Rng& rng);

// ---------------------------------------------------------------- 26.4 Fresnel

// The fractions of the incident power that an interface between two dielectrics reflects, for
// light polarized perpendicular to the plane of incidence (s) and parallel to it (p).
struct Reflectance {
    double s = 0; // perpendicular (senkrecht), 0..1
    double p = 0; // parallel, 0..1
};

// Task 26.4 (§26.5): Fresnel's reflectances for light arriving at the angle theta_i (cosThetaI
// in [0, 1]) in a medium of refractive index etaI, at a medium of index etaT. Snell's law gives
// the refracted angle; where it has none (total internal reflection, etaI > etaT past the
// critical angle, and exactly at it) both reflectances are 1. An index that is not > 0 (or not
// a number) throws cg::InputError with a message that says "refractive index".
Reflectance fresnel(double cosThetaI, double etaI, double etaT);

// Task 26.4 (§26.5.1): the reflectance of unpolarized light, the mean of s and p.
double fresnelUnpolarized(double cosThetaI, double etaI, double etaT);

// Task 26.4 (§26.5.1): Schlick's approximation of it: R0 + (1 - R0) (1 - cos theta)^5, R0 the
// reflectance at normal incidence and theta the angle on the side of the smaller index (the
// refracted angle when etaI > etaT); 1 under total internal reflection.
double schlick(double cosThetaI, double etaI, double etaT);

} // namespace rad
