// Helpers shared by lab 31-radiosity's tests: the published closed-form form factors (J. R.
// Howell, "A Catalog of Radiation Heat Transfer Configuration Factors": cases C-11, C-14, the
// general parallel pair and a small area below a rectangle's corner), written out here from the
// formulas, not from the student's code; and a Monte Carlo estimator of the patches' radiosity, a random walk through the same
// box, written here in the tests (not by the student) as lab 31's stand-in for lab 32's path
// tracer (whose code the release ships unwritten).
#pragma once
#include "box.h"
#include "cg/rng.h"
#include "cg/stats.h"
#include "cg/testing.h"
#include "radiosity.h"
#include <cmath>
#include <cstdlib>
#include <gtest/gtest.h>
#include <optional>
#include <vector>

namespace lab31::testing {

// Every seed of these tests, moved by CG_CALIBRATION_SEED (tools/labs calibrate): the
// instructor's check that the thresholds hold at other seeds too, and catch every mutant there.
inline uint64_t seeded(uint64_t seed) {
    static const uint64_t shift = [] {
        const char* v = std::getenv("CG_CALIBRATION_SEED");
        return v ? std::strtoull(v, nullptr, 10) : 0ull;
    }();
    return seed + 1000003ull * shift;
}

// ---------------------------------------------------------------- Howell's closed forms

// C-11: two directly opposed parallel rectangles a x b, a distance c apart.
inline double howellParallelOpposed(double a, double b, double c) {
    const double x = a / c, y = b / c;
    const double x2 = 1 + x * x, y2 = 1 + y * y;
    return 2.0 / (M_PI * x * y) *
           (0.5 * std::log(x2 * y2 / (x2 + y * y)) + x * std::sqrt(y2) * std::atan(x / std::sqrt(y2)) +
            y * std::sqrt(x2) * std::atan(y / std::sqrt(x2)) - x * std::atan(x) -
            y * std::atan(y));
}

// C-14: from a rectangle w wide to a perpendicular one h high, sharing an edge of length l.
inline double howellPerpendicularCommonEdge(double l, double w, double h) {
    const double W = w / l, H = h / l, W2 = W * W, H2 = H * H, S = W2 + H2;
    const double a = (1 + W2) * (1 + H2) / (1 + S);
    const double b = W2 * (1 + S) / ((1 + W2) * S);
    const double c = H2 * (1 + S) / ((1 + H2) * S);
    return 1.0 / (M_PI * W) *
           (W * std::atan(1 / W) + H * std::atan(1 / H) - std::sqrt(S) * std::atan(1 / std::sqrt(S)) +
            0.25 * (std::log(a) + W2 * std::log(b) + H2 * std::log(c)));
}

// Parallel rectangles in general position (the sum over corners that Howell's catalogue gives
// for C-11's generalization): [x1, x2] x [y1, y2] to [xi1, xi2] x [eta1, eta2], planes z apart.
inline double howellParallelGeneral(double x1, double x2, double y1, double y2, double xi1,
                                    double xi2, double eta1, double eta2, double z) {
    const auto g = [z](double x, double y) {
        const double r1 = std::sqrt(x * x + z * z), r2 = std::sqrt(y * y + z * z);
        double t = -0.5 * z * z * std::log(x * x + y * y + z * z);
        if (r1 > 0) t += y * r1 * std::atan(y / r1);
        if (r2 > 0) t += x * r2 * std::atan(x / r2);
        return t / (2 * M_PI);
    };
    const double xs[2] = {x1, x2}, ys[2] = {y1, y2}, xis[2] = {xi1, xi2}, etas[2] = {eta1, eta2};
    double sum = 0;
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j)
            for (int k = 0; k < 2; ++k)
                for (int l = 0; l < 2; ++l)
                    sum += ((i + j + k + l) % 2 ? -1 : 1) * g(xs[i] - xis[k], ys[j] - etas[l]);
    return sum / ((x2 - x1) * (y2 - y1));
}

// A small area to a parallel rectangle a x b, on the normal through one of its corners, c away: (1 / 2 pi) (A / sqrt(1 + A^2) atan(B / sqrt(1 + A^2)) + B / sqrt(1 + B^2)
// atan(A / sqrt(1 + B^2))), A = a / c, B = b / c.
inline double howellPointParallelCorner(double a, double b, double c) {
    const double A = a / c, B = b / c, sa = std::sqrt(1 + A * A), sb = std::sqrt(1 + B * B);
    return (A / sa * std::atan(B / sa) + B / sb * std::atan(A / sb)) / (2 * M_PI);
}

// A patch in the plane z = h, [x1, x2] x [y1, y2], facing down (-z): the ceiling over a floor.
inline Patch ceilingPatch(double x1, double x2, double y1, double y2, double h) {
    Patch p;
    p.corner = {x1, y1, h};
    p.edgeU = {0, y2 - y1, 0};
    p.edgeV = {x2 - x1, 0, 0}; // (0, dy, 0) x (dx, 0, 0) = (0, 0, -dx dy): facing down
    return p;
}
// The same on the floor z = 0, facing up.
inline Patch floorPatch(double x1, double x2, double y1, double y2) {
    Patch p;
    p.corner = {x1, y1, 0};
    p.edgeU = {x2 - x1, 0, 0};
    p.edgeV = {0, y2 - y1, 0};
    return p;
}
// In the wall x = 0, [y1, y2] x [z1, z2], facing +x.
inline Patch wallPatch(double y1, double y2, double z1, double z2) {
    Patch p;
    p.corner = {0, y1, z1};
    p.edgeU = {0, y2 - y1, 0};
    p.edgeV = {0, 0, z2 - z1};
    return p;
}

// ---------------------------------------------------------------- the Monte Carlo estimator

// Where a ray from `origin` along `dir` first meets a patch of the box (front faces only), or
// -1: out through the open front.
inline int firstPatchHit(const Box& box, const glm::dvec3& origin, const glm::dvec3& dir,
                         int from, glm::dvec3& hitPoint) {
    double best = 1e300;
    int hit = -1;
    for (size_t i = 0; i < box.patches.size(); ++i) {
        if (int(i) == from) continue;
        const Patch& p = box.patches[i];
        const glm::dvec3 n = p.normal();
        const double denom = glm::dot(n, dir);
        if (denom >= 0) continue; // parallel, or seen from behind
        const double t = glm::dot(p.corner - origin, n) / denom;
        if (t <= 1e-12 || t >= best) continue;
        const glm::dvec3 q = origin + t * dir - p.corner;
        const double s = glm::dot(q, p.edgeU) / glm::dot(p.edgeU, p.edgeU);
        const double u = glm::dot(q, p.edgeV) / glm::dot(p.edgeV, p.edgeV);
        if (s < 0 || s > 1 || u < 0 || u > 1) continue;
        best = t;
        hit = int(i);
        hitPoint = origin + t * dir;
    }
    return hit;
}

// B_i = E_i + rho_i sum_j F_ij B_j read as an expectation (§31.10 with §31.5's estimators): from
// a point uniform on patch i, a cosine-weighted direction meets patch j with probability exactly
// F_ij, so E_i + rho_i B_j (j drawn that way) has mean B_i; B_j is estimated the same way, a
// random walk with Russian roulette. Its mean is the exact solution of the same discrete system
// the student solves (with exact form factors), so a z-test on it has no discretization bias.
struct PatchEstimate {
    cg::RunningStats channel[3];
};

inline PatchEstimate estimatePatch(const Box& box, int start, int walks, cg::Rng& rng) {
    PatchEstimate e;
    for (int w = 0; w < walks; ++w) {
        int current = start;
        glm::dvec3 value = box.patches[start].emission;
        glm::dvec3 throughput = box.patches[start].reflectance;
        for (int depth = 0; depth < 1000; ++depth) {
            const double q = std::min(1.0, std::max({throughput.x, throughput.y, throughput.z}));
            if (q <= 0) break;
            if (q < 0.5) { // Russian roulette, unbiased: survivors weighted by 1 / q
                if (rng.uniformDouble() >= q) break;
                throughput /= q;
            }
            const Patch& p = box.patches[current];
            const glm::dvec3 x = p.point(rng.uniformDouble(), rng.uniformDouble());
            const glm::dvec3 n = p.normal();
            const glm::dvec3 t1 = glm::normalize(p.edgeU), t2 = glm::cross(n, t1);
            const double r = std::sqrt(rng.uniformDouble()), phi = 2 * M_PI * rng.uniformDouble();
            const glm::dvec3 dir = r * std::cos(phi) * t1 + r * std::sin(phi) * t2 +
                                   std::sqrt(std::max(0.0, 1 - r * r)) * n;
            glm::dvec3 hit;
            const int next = firstPatchHit(box, x, dir, current, hit);
            if (next < 0) break;
            value += throughput * box.patches[next].emission;
            throughput *= box.patches[next].reflectance;
            current = next;
        }
        for (int c = 0; c < 3; ++c) e.channel[c].add(value[c]);
    }
    return e;
}

using Solver = Solution (*)(const std::vector<Patch>&, const FormFactors&, const SolveOptions&);
// Every row of F summed.
inline std::vector<double> rowSums(const FormFactors& f) {
    std::vector<double> sums(size_t(f.size), 0.0);
    for (int i = 0; i < f.size; ++i)
        for (int j = 0; j < f.size; ++j) sums[size_t(i)] += f(i, j);
    return sums;
}

} // namespace lab31::testing
