// Lab 29-light-transport: your file. Book chapter 29, "Light Transport" (§29.2-29.8).
//
// Tasks, in order (handouts/29-light-transport.md has the details, the pictures and the
// extremes):
//   29.1 transportKernel                    the kernel of the rendering equation's area form
//   29.2 exactRadiance, exactPartialSum     the sphere's rendering equation solved by hand
//   29.3 zoneEmission, transportMatrix,     the series of bounces, summed on a discretized
//        neumannSeries                      transport operator
//   29.4 scatter, tracePath, pathRadiance   Monte Carlo path tracing, with Russian roulette
//   29.5 heckbertString, compileHeckbert,   Heckbert's classes of light paths, and the light
//        radianceOfClass                    each class carries
//
// Each CG_TODO throws "not implemented" until you replace it with your code.
#include "light_transport.h"

#include "cg/error.h"
#include <algorithm>
#include <cmath>
#include <memory>

namespace lt {

// Task 29.1 (§29.2.1, §29.4): (rho / pi) cos(theta_x) cos(theta_y) / r^2, each cosine clamped
// at 0. The direction from x to y is (y - x) / r; from y back to x it is the opposite.
double transportKernel(const glm::dvec3& x, const glm::dvec3& nx, const glm::dvec3& y,
                       const glm::dvec3& ny, double albedo) {
    CG_TODO("Task 29.1: the kernel (rho / pi) cos cos / r^2");
}

// Task 29.2 (§29.6): write A for the mean of L over the wall and average
// L(y) = Le(y) + rho A over the wall: A = mean(Le) + rho A. Solve for A.
double exactRadiance(const SphereScene& s, const glm::dvec3& y) {
    CG_TODO("Task 29.2: the exact radiance on the sphere");
}

// Task 29.2 (§29.6, §29.7): bounce k >= 1 adds rho^k times the mean emission everywhere;
// sum the geometric series from k = 1 to `bounces`.
double exactPartialSum(const SphereScene& s, const glm::dvec3& y, int bounces) {
    CG_TODO("Task 29.2: the exact sum of the first bounces");
}

// Task 29.3 (§29.7): zone i is [z0, z1] = [-R + 2R i / n, ...]; the cap is [capZ R, R].
std::vector<double> zoneEmission(const SphereScene& s, int zones) {
    CG_TODO("Task 29.3: each zone's mean emission");
}

// Task 29.3 (§29.4, §29.7): each zone has the area 4 pi R^2 / n; the points are on the circle
// of radius sqrt(R^2 - z^2) at the zone's middle z.
std::vector<double> transportMatrix(const SphereScene& s, int zones) {
    CG_TODO("Task 29.3: the transport operator on zone means");
}

// Task 29.3 (§29.7): S_0 = Le; S_k = Le + T S_(k-1).
std::vector<std::vector<double>> neumannSeries(const std::vector<double>& T,
                                               const std::vector<double>& Le, int bounces) {
    CG_TODO("Task 29.3: the partial sums of the Neumann series");
}

// Task 29.4 (§29.5, §29.7): pick the event from u.x, then the direction and the weight.
// The mirror direction of d about n is d - 2 (d . n) n.
Bounce scatter(const SphereScene& s, const glm::dvec3& y, const glm::dvec3& incoming,
               const glm::dvec3& u, bool roulette) {
    CG_TODO("Task 29.4: one scattering event, with or without Russian roulette");
}

// Task 29.4 (§29.7): hit, record, scatter, until the path ends.
void tracePath(const SphereScene& s, const glm::dvec3& eye, const glm::dvec3& direction,
               cg::Rng& rng, const TraceOptions& options, Path& path) {
    CG_TODO("Task 29.4: trace a path through the sphere");
}

// Task 29.4 (§29.7): the sum of throughput * emitted.
double pathRadiance(const Path& path) {
    CG_TODO("Task 29.4: the radiance a path brings to the eye");
}

// Task 29.5 (§29.8): 'L', the events of vertices k - 1 down to 0, 'E'.
std::string heckbertString(const Path& path, size_t k) {
    CG_TODO("Task 29.5: the light path's Heckbert string");
}

// Task 29.5 (§29.8): parse once, into a graph the matcher then runs over each string.
HeckbertMatcher compileHeckbert(const std::string& pattern) {
    CG_TODO("Task 29.5: compile a Heckbert regular expression");
}

// Task 29.5 (§29.8): the terms of pathRadiance whose strings match.
double radianceOfClass(const Path& path, const HeckbertMatcher& matches) {
    CG_TODO("Task 29.5: the radiance of the paths of one class");
}

} // namespace lt
