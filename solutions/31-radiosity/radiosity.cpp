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
    const glm::dvec3 d = xj - xi;
    const double r2 = glm::dot(d, d);
    const double r = std::sqrt(r2);
    const double cosI = glm::dot(ni, d) / r;  // at xi, towards xj
    const double cosJ = -glm::dot(nj, d) / r; // at xj, towards xi
    if (!(cosI > 0.0) || !(cosJ > 0.0)) return 0.0;
    return cosI * cosJ / (M_PI * r2);
}

// Task 31.1 (§31.10): F_ij = (1 / A_i) int_Ai int_Aj kernel dA_j dA_i; on n x n cells of each,
// (1 / n^2) sum over i's cells of sum over j's cells of kernel * (A_j / n^2).
double formFactorByQuadrature(const Patch& from, const Patch& to, int n) {
    const glm::dvec3 ni = from.normal(), nj = to.normal();
    const double cellArea = to.area() / (double(n) * n); // m^2, a cell of `to`
    double sum = 0.0;
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) {
            const glm::dvec3 xi = from.point((a + 0.5) / n, (b + 0.5) / n);
            for (int c = 0; c < n; ++c)
                for (int d = 0; d < n; ++d) {
                    const glm::dvec3 xj = to.point((c + 0.5) / n, (d + 0.5) / n);
                    sum += differentialFormFactor(xi, ni, xj, nj) * cellArea;
                }
        }
    return sum / (double(n) * n);
}

// Task 31.2 (§31.10): gamma_k = atan2(|R_k x R_k+1|, R_k . R_k+1) keeps its digits for tiny and
// for nearly straight angles; an edge whose line passes through x (cross product 0) adds 0.
double pointToPatchFormFactor(const glm::dvec3& x, const glm::dvec3& n, const Patch& to) {
    const glm::dvec3 corners[4] = {to.corner, to.corner + to.edgeU,
                                   to.corner + to.edgeU + to.edgeV, to.corner + to.edgeV};
    double sum = 0.0;
    for (int k = 0; k < 4; ++k) {
        const glm::dvec3 a = corners[k] - x, b = corners[(k + 1) % 4] - x;
        const glm::dvec3 c = glm::cross(a, b);
        const double length = glm::length(c);
        if (length == 0.0) continue;
        const double gamma = std::atan2(length, glm::dot(a, b)); // the edge's angle seen from x
        sum += gamma * glm::dot(c, n) / length;
    }
    return -sum / (2.0 * M_PI);
}

// Task 31.2 (§31.10): F_ij = (1 / A_i) int_Ai F(dA_i -> A_j) dA_i by the midpoint rule.
double formFactor(const Patch& from, const Patch& to, int n) {
    const glm::dvec3 ni = from.normal();
    double sum = 0.0;
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b)
            sum += pointToPatchFormFactor(from.point((a + 0.5) / n, (b + 0.5) / n), ni, to);
    return sum / (double(n) * n);
}

// Task 31.3 (§31.10): integrate each pair once, i < j, and F_ji = A_i F_ij / A_j.
FormFactors formFactorMatrix(const std::vector<Patch>& patches, int n) {
    const int size = int(patches.size());
    FormFactors f(size);
    for (int i = 0; i < size; ++i)
        for (int j = i + 1; j < size; ++j) {
            f(i, j) = formFactor(patches[i], patches[j], n);
            f(j, i) = patches[i].area() * f(i, j) / patches[j].area();
        }
    return f;
}

// Task 31.4 (§31.10): B^(k+1) = E + rho F B^(k), into a second array so that every patch reads
// the previous sweep's values.
Solution solveJacobi(const std::vector<Patch>& patches, const FormFactors& f,
                     const SolveOptions& options) {
    const int size = int(patches.size());
    double scale = 0.0; // the largest emission, W/m^2
    std::vector<glm::dvec3> b(size), next(size);
    for (int i = 0; i < size; ++i) {
        b[i] = patches[i].emission;
        scale = std::max({scale, b[i].x, b[i].y, b[i].z});
    }
    Solution s;
    for (int sweep = 1; sweep <= options.maxSweeps; ++sweep) {
        double change = 0.0;
        for (int i = 0; i < size; ++i) {
            glm::dvec3 gathered(0.0); // sum_j F_ij B_j
            for (int j = 0; j < size; ++j) gathered += f(i, j) * b[j];
            next[i] = patches[i].emission + patches[i].reflectance * gathered;
            const glm::dvec3 d = glm::abs(next[i] - b[i]);
            change = std::max({change, d.x, d.y, d.z});
        }
        b.swap(next);
        s.sweeps = sweep;
        s.changes.push_back(change);
        if (change <= options.tolerance * scale) {
            s.converged = true;
            break;
        }
    }
    s.radiosity = b;
    return s;
}

// Task 31.5 (§31.10): one array, updated in place: B_i is overwritten before B_i+1 is gathered.
Solution solveGaussSeidel(const std::vector<Patch>& patches, const FormFactors& f,
                          const SolveOptions& options) {
    const int size = int(patches.size());
    double scale = 0.0; // the largest emission, W/m^2
    std::vector<glm::dvec3> b(size);
    for (int i = 0; i < size; ++i) {
        b[i] = patches[i].emission;
        scale = std::max({scale, b[i].x, b[i].y, b[i].z});
    }
    Solution s;
    for (int sweep = 1; sweep <= options.maxSweeps; ++sweep) {
        double change = 0.0;
        for (int i = 0; i < size; ++i) {
            glm::dvec3 gathered(0.0); // sum_j F_ij B_j, the fresh B_j for j < i
            for (int j = 0; j < size; ++j) gathered += f(i, j) * b[j];
            const glm::dvec3 updated = patches[i].emission + patches[i].reflectance * gathered;
            const glm::dvec3 d = glm::abs(updated - b[i]);
            change = std::max({change, d.x, d.y, d.z});
            b[i] = updated;
        }
        s.sweeps = sweep;
        s.changes.push_back(change);
        if (change <= options.tolerance * scale) {
            s.converged = true;
            break;
        }
    }
    s.radiosity = b;
    return s;
}

} // namespace lab31
