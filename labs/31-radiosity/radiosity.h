// Lab 31-radiosity: the discretization approach to the rendering equation (book §31.10).
//
// The scene is a box of diffuse rectangles ("patches"), each with one radiosity B (W/m^2,
// the power per unit area leaving it, the same all over the patch), an emitted exitance E and a
// reflectance rho, per RGB channel. With F_ij the form factor (the fraction of the light that
// leaves patch i diffusely and arrives at patch j), every patch balances
//
//     B_i = E_i + rho_i sum_j F_ij B_j                                  (§31.10)
//
// a linear system that Jacobi and Gauss-Seidel iteration solve. The box is convex and empty, so
// every patch sees every other one whole: there is no visibility term to compute, and every
// patch lies wholly in front of every other patch's plane (or in it). Radiance is B / pi.
//
// Lengths in metres (m), areas in m^2, form factors without unit (0..1).
//
// This header is given: read it, don't edit it. You write the functions in radiosity.cpp.
#pragma once
#include "cg/todo.h" // CG_TODO, in the starter
#include <cmath>
#include <glm/glm.hpp>
#include <vector>

namespace lab31 {

// A rectangle: the points corner + s edgeU + t edgeV for s, t in [0, 1], edgeU perpendicular to
// edgeV. It faces (emits and receives on the side of) normal() = edgeU x edgeV, normalized.
struct Patch {
    glm::dvec3 corner{0.0};          // m
    glm::dvec3 edgeU{1.0, 0.0, 0.0}; // m
    glm::dvec3 edgeV{0.0, 1.0, 0.0}; // m
    glm::dvec3 reflectance{0.0};     // rho per channel, 0..1 (below 1)
    glm::dvec3 emission{0.0};        // emitted exitance E per channel, W/m^2

    double area() const { return glm::length(glm::cross(edgeU, edgeV)); } // m^2
    glm::dvec3 normal() const { return glm::normalize(glm::cross(edgeU, edgeV)); }
    glm::dvec3 point(double s, double t) const { return corner + s * edgeU + t * edgeV; }
    glm::dvec3 centre() const { return point(0.5, 0.5); }
};

// The form factors of a scene of `size` patches: F(i, j) is F_ij, row i for patch i.
struct FormFactors {
    int size = 0;
    std::vector<double> values; // size * size, row by row

    explicit FormFactors(int n = 0) : size(n), values(size_t(n) * size_t(n), 0.0) {}
    double& operator()(int i, int j) { return values[size_t(i) * size_t(size) + size_t(j)]; }
    double operator()(int i, int j) const { return values[size_t(i) * size_t(size) + size_t(j)]; }
};

// When an iteration stops: after the first sweep whose largest change, over every patch and
// channel, is at most tolerance times the largest emission in the scene; or, unconverged, after
// maxSweeps sweeps.
struct SolveOptions {
    double tolerance = 1e-6; // relative to the largest E
    int maxSweeps = 100000;
};

struct Solution {
    std::vector<glm::dvec3> radiosity; // B per patch and channel, W/m^2
    int sweeps = 0;                    // sweeps made (each updates every patch once)
    bool converged = false;            // the tolerance was met within maxSweeps
    std::vector<double> changes;       // the largest change of each sweep, W/m^2, in order
};

// ---------------------------------------------------------------- 31.1 the kernel, by quadrature

// Task 31.1 (§31.10): the form factor's kernel between two points: the differential form
// factor from a small area at xi (unit normal ni) to one at xj (unit normal nj), per unit area
// of the second: cos(theta_i) cos(theta_j) / (pi r^2), each cosine measured from its own normal
// towards the other point, and 0 when either point is behind the other's surface, or when the
// two points coincide (no direction joins them: 0, never 0 / 0). In 1/m^2.
double differentialFormFactor(const glm::dvec3& xi, const glm::dvec3& ni, const glm::dvec3& xj,
                              const glm::dvec3& nj);

// Task 31.1 (§31.10): F_ij by the midpoint rule on both patches: n x n equal cells on each, the
// kernel between every pair of cell centres times the cell's area on j, averaged over i's
// cells. Converges as n grows, but two patches much nearer than a cell's size are its undoing.
double formFactorByQuadrature(const Patch& from, const Patch& to, int n);

// ---------------------------------------------------------------- 31.2 the inner integral exactly

// Task 31.2 (§31.10): the form factor from a small area at x (unit normal n) to the whole patch
// `to`, exactly, by Lambert's contour integral over its four edges: with R_k the vectors from x
// to its corners in the patch's own order (corner, + edgeU, + edgeU + edgeV, + edgeV: counter-
// clockwise about its normal), gamma_k the angle between R_k and R_{k+1} and u_k the unit vector
// along R_k x R_{k+1}, F = -(1 / (2 pi)) sum_k gamma_k (u_k . n): positive when `to` faces x.
// Bounded (at most 1) however near x is to the patch, as long as x is not on its edges.
double pointToPatchFormFactor(const glm::dvec3& x, const glm::dvec3& n, const Patch& to);

// Task 31.2 (§31.10): F_ij as the average of pointToPatchFormFactor over the centres of n x n
// equal cells of `from`: the inner integral exact, only the outer one numerical. Finite for
// patches that touch or nearly touch.
double formFactor(const Patch& from, const Patch& to, int n);

// ---------------------------------------------------------------- 31.3 the matrix

// Task 31.3 (§31.10): every F_ij of the scene, each by formFactor(i, j, n), using reciprocity,
// A_i F_ij = A_j F_ji, to get each F_ji from its F_ij rather than integrating twice. A flat
// patch does not see itself: F_ii = 0.
FormFactors formFactorMatrix(const std::vector<Patch>& patches, int n);

// ---------------------------------------------------------------- 31.4, 31.5 the iterations

// Task 31.4 (§31.10): Jacobi iteration. Starting from B = E, each sweep computes every new
// B_i = E_i + rho_i sum_j F_ij B_j from the previous sweep's B alone; stops as SolveOptions
// says. Records each sweep's largest change.
Solution solveJacobi(const std::vector<Patch>& patches, const FormFactors& f,
                     const SolveOptions& options = {});

// Task 31.5 (§31.10): Gauss-Seidel iteration: the same update, patch after patch in order,
// each using the values already updated in this sweep (patches 0..i-1) and the previous
// sweep's for the rest. Same start, stop and record as solveJacobi.
Solution solveGaussSeidel(const std::vector<Patch>& patches, const FormFactors& f,
                          const SolveOptions& options = {});

} // namespace lab31
