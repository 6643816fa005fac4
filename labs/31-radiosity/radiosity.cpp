// Lab 31-radiosity: your file. Book chapter 31, "Computing Solutions to the Rendering Equation"
// (§31.10, the discretization approach: radiosity).
//
// Tasks, in order (handouts/31-radiosity.md has the details, the pictures and the extremes):
//   31.1 differentialFormFactor, formFactorByQuadrature   the kernel, and F_ij by quadrature
//   31.2 pointToPatchFormFactor, formFactor               the inner integral exactly (Lambert)
//   31.3 formFactorMatrix                                 every F_ij, with reciprocity
//   31.4 solveJacobi                                      B = E + rho F B, sweep by sweep
//   31.5 solveGaussSeidel                                 the same, with the freshest values
//
// Each CG_TODO throws "not implemented" until you replace it with your code.
#include "radiosity.h"

#include <algorithm>
#include <cmath>

namespace lab31 {

// Task 31.1 (§31.10): d = xj - xi, r = |d|; cos_i = ni . d / r and cos_j = -nj . d / r, each
// clamped at 0 (a point behind the other's surface receives nothing from it).
double differentialFormFactor(const glm::dvec3& xi, const glm::dvec3& ni, const glm::dvec3& xj,
                              const glm::dvec3& nj) {
    CG_TODO("Task 31.1: the differential form factor cos cos / (pi r^2)");
}

// Task 31.1 (§31.10): F_ij = (1 / A_i) int_Ai int_Aj kernel dA_j dA_i; on n x n cells of each,
// (1 / n^2) sum over i's cells of sum over j's cells of kernel * (A_j / n^2).
double formFactorByQuadrature(const Patch& from, const Patch& to, int n) {
    CG_TODO("Task 31.1: the form factor by the midpoint rule on both patches");
}

// Task 31.2 (§31.10): gamma_k = atan2(|R_k x R_k+1|, R_k . R_k+1) keeps its digits for tiny and
// for nearly straight angles; an edge whose line passes through x (cross product 0) adds 0.
double pointToPatchFormFactor(const glm::dvec3& x, const glm::dvec3& n, const Patch& to) {
    CG_TODO("Task 31.2: the point-to-patch form factor by Lambert's contour integral");
}

// Task 31.2 (§31.10): F_ij = (1 / A_i) int_Ai F(dA_i -> A_j) dA_i by the midpoint rule.
double formFactor(const Patch& from, const Patch& to, int n) {
    CG_TODO("Task 31.2: the form factor with the inner integral exact");
}

// Task 31.3 (§31.10): integrate each pair once, i < j, and F_ji = A_i F_ij / A_j.
FormFactors formFactorMatrix(const std::vector<Patch>& patches, int n) {
    CG_TODO("Task 31.3: every form factor, with reciprocity");
}

// Task 31.4 (§31.10): B^(k+1) = E + rho F B^(k), into a second array so that every patch reads
// the previous sweep's values.
Solution solveJacobi(const std::vector<Patch>& patches, const FormFactors& f,
                     const SolveOptions& options) {
    CG_TODO("Task 31.4: Jacobi iteration");
}

// Task 31.5 (§31.10): one array, updated in place: B_i is overwritten before B_i+1 is gathered.
Solution solveGaussSeidel(const std::vector<Patch>& patches, const FormFactors& f,
                          const SolveOptions& options) {
    CG_TODO("Task 31.5: Gauss-Seidel iteration");
}

} // namespace lab31
