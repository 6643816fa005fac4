// Lab 29-light-transport: the rendering equation, solved three ways on one scene (book chapter
// 29, §29.2-29.8).
//
// The scene (sphere_scene.h) is the inside of a hollow sphere with a glowing cap. Its
// rendering equation has an answer you can write down (Task 29.2), so each way of solving it
// can be held to that answer: the series of bounces, summed numerically on a discretized
// transport operator (Task 29.3), and Monte Carlo path tracing (Task 29.4). Task 29.5 sorts the
// traced paths into Heckbert's classes, L(D|S)*E and its relatives, and measures how much of
// the light each class carries.
//
// Radiance is one number here (a grey scene), in W/(m^2 sr).
//
// This header is given: read it, don't edit it. You write the functions in
// light_transport.cpp.
#pragma once
#include "cg/rng.h"
#include "cg/todo.h" // CG_TODO, in the starter
#include "sphere_scene.h"
#include <functional>
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace lt {

// ---------------------------------------------------------------- 29.1 the transport kernel

// Task 29.1 (§29.2.1, §29.4): the rendering equation in its area form says the radiance
// scattered at x towards anywhere (a Lambertian surface sends the same radiance every way) is
// the integral over the other surfaces' points y of kernel(x, y) L(y) dA(y), where for a
// Lambertian surface of albedo rho at x
//     kernel = (rho / pi) * cos(theta_x) * cos(theta_y) / |x - y|^2,
// theta_x the angle between x's unit normal nx and the direction to y, theta_y between ny and
// the direction back to x. A point behind either surface (a cosine below 0) contributes 0.
// Assumes x and y see each other (true inside the sphere) and x != y.
double transportKernel(const glm::dvec3& x, const glm::dvec3& nx, const glm::dvec3& y,
                       const glm::dvec3& ny, double albedo);

// ---------------------------------------------------------------- 29.2 the worked example

// Task 29.2 (§29.6): the exact solution of the sphere's rendering equation at a point y of the
// wall, for a Lambertian wall (s.specularAlbedo == 0) or a wall that glows everywhere
// (s.capZ <= -1; then rho = rho_d + rho_s). On the sphere the kernel is the same for every
// pair of points (Task 29.1 shows which constant), so the scattered part of L is the same
// everywhere: L(y) = Le(y) + rho * (the mean of L over the wall). Average both sides.
double exactRadiance(const SphereScene& s, const glm::dvec3& y);

// Task 29.2 (§29.6, §29.7): the exact sum of the first bounces + 1 terms of the series
// L = Le + T Le + T^2 Le + ... at y (T the transport operator): the light of the paths with
// at most `bounces` scattering events (bounces >= 0). Same conditions as exactRadiance.
double exactPartialSum(const SphereScene& s, const glm::dvec3& y, int bounces);

// ---------------------------------------------------------------- 29.3 the series, numerically

// The wall cut into n zones of equal area: zone i holds the points with
// z in [-R + 2R i / n, -R + 2R (i + 1) / n] (i = 0 south, n - 1 north).

// Task 29.3 (§29.7): the mean emitted radiance of each zone: Le times the fraction of the zone
// inside the cap.
std::vector<double> zoneEmission(const SphereScene& s, int zones);

// Task 29.3 (§29.4, §29.7): the transport operator on zone means, an n x n matrix in row-major
// order (entry i * n + j): T_ij = kernel(x_i, y_j) * area of zone j, the kernel of Task 29.1
// with the Lambertian albedo rho_d, between the point x_i of zone i at azimuth 0 and the point
// y_j of zone j at azimuth pi, both at their zone's middle z. (On a sphere any two points of
// two zones give the same kernel; these two are never the same point.)
std::vector<double> transportMatrix(const SphereScene& s, int zones);

// Task 29.3 (§29.7): the partial sums of the Neumann series L = Le + T Le + T^2 Le + ...:
// element k of the result is S_k = Le + T Le + ... + T^k Le, for k = 0 .. bounces, each a
// vector of the zones' radiances. Compute them by S_0 = Le, S_k = Le + T S_(k-1), one matrix
// product per bounce. T is n x n in row-major order, Le has n entries, bounces >= 0.
std::vector<std::vector<double>> neumannSeries(const std::vector<double>& T,
                                               const std::vector<double>& Le, int bounces);

// ---------------------------------------------------------------- 29.4 path tracing

// One scattering event at a point of the wall.
struct Bounce {
    char event = 'A';     // 'D' diffuse, 'S' specular (the mirror), 'A' absorbed: the path ends
    glm::dvec3 direction; // unit, the new direction of travel ('D' and 'S')
    double weight = 0.0;  // f cos(theta) / (pdf of the direction * probability of the event)
};

// Task 29.4 (§29.5, §29.7): scatter the light arriving at wall point y travelling along the
// unit vector `incoming`, from three uniform numbers u in [0, 1)^3. u.x picks the event:
//   with roulette (Russian roulette): 'D' when u.x < rho_d, 'S' when u.x < rho_d + rho_s, else
//     'A', so a path survives a bounce with probability rho = rho_d + rho_s;
//   without: 'S' when u.x < rho_s / rho, else 'D' (and 'A' only when rho = 0).
// 'D': direction = cosineDirection(n, u.y, u.z) about the inward normal n (sphere_scene.h),
// weight = f_d cos(theta) / (cosineDensity * P(D)), f_d = rho_d / pi the Lambertian BRDF.
// 'S': the mirror direction of `incoming` about n, weight = rho_s / P(S) (the mirror's f cos /
// pdf is rho_s: an impulse, §29.5). 'A': weight 0.
Bounce scatter(const SphereScene& s, const glm::dvec3& y, const glm::dvec3& incoming,
               const glm::dvec3& u, bool roulette);

// A traced path: its vertices on the wall, nearest the eye first.
struct PathVertex {
    glm::dvec3 point;      // on the wall
    double emitted = 0;    // Le(point)
    double throughput = 0; // the product of the weights of the bounces before this vertex
    char event = 'A';      // how the path left this vertex: 'D', 'S', or 'A' (it ended here)
};
struct Path {
    glm::dvec3 eye;                  // where the path starts (the eye, inside the sphere)
    std::vector<PathVertex> vertices; // vertices[0] is the first wall point the eye ray meets
};

struct TraceOptions {
    int maxBounces = -1;   // at most this many scattering events; -1: no limit (roulette only)
    bool roulette = true;  // Russian roulette ends paths (Task 29.4's scatter)
};

// Task 29.4 (§29.7): trace a path from `eye` along the unit vector `direction`, into `path`
// (cleared first; its capacity is reused, so a renderer calls it with one Path per thread).
// At each wall hit (wallHit) append a vertex with its emission and throughput; stop after
// maxBounces scattering events, or when scatter says 'A'. Each scatter takes three numbers
// from rng, u = (rng.uniformDouble(), rng.uniformDouble(), rng.uniformDouble()). The last
// vertex's event is 'A' (whether absorbed or cut off by maxBounces).
void tracePath(const SphereScene& s, const glm::dvec3& eye, const glm::dvec3& direction,
               cg::Rng& rng, const TraceOptions& options, Path& path);

// Task 29.4 (§29.7): the radiance a traced path brings to the eye: the sum over its vertices
// of throughput * emitted, each emission counted once.
double pathRadiance(const Path& path);

// ---------------------------------------------------------------- 29.5 classifying paths

// Task 29.5 (§29.8): Heckbert's string of the light that leaves vertex k of the path
// (k < path.vertices.size()): read from the light to the eye, 'L', then the events of vertices
// k - 1, ..., 0 (each 'D' or 'S'), then 'E'. Light emitted at the first vertex is "LE"; light
// from vertex 2 that scattered diffusely at vertex 1 and off the mirror at vertex 0 is "LDSE".
std::string heckbertString(const Path& path, size_t k);

// A compiled pattern: true when the whole string matches it.
using HeckbertMatcher = std::function<bool(const std::string& lightPath)>;

// Task 29.5 (§29.8): compile one of Heckbert's regular expressions over the letters L, D, S
// and E: concatenation, alternation a|b, grouping (a), and the postfix operators * (zero or
// more), + (one or more) and ? (zero or one), binding tighter than concatenation, which binds
// tighter than |. An empty pattern (or an empty side of |) matches the empty string. A pattern
// that is not one (a letter other than L, D, S, E; an unbalanced parenthesis; an operator
// with nothing before it) throws cg::InputError with a one-line message naming the character
// and its position ("pattern 'L(DE': '(' at character 2 is never closed").
HeckbertMatcher compileHeckbert(const std::string& pattern);

// Task 29.5 (§29.8): the part of pathRadiance(path) carried by the light whose Heckbert
// string (heckbertString) the matcher accepts.
double radianceOfClass(const Path& path, const HeckbertMatcher& matches);

} // namespace lt
