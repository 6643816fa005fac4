// Lab 25-mesh-processing (given): distance.h says what is measured.
#include "distance.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <stdexcept>

namespace mp {

namespace {

// The point of triangle (a, b, c) nearest to p (Ericson, Real-Time Collision Detection, 5.1.5).
glm::dvec3 nearestOnTriangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                             const glm::dvec3& c) {
    const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) return a;
    const glm::dvec3 bp = p - b;
    const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
    const glm::dvec3 cp = p - c;
    const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
        return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    const double denom = 1 / (va + vb + vc);
    return a + ab * (vb * denom) + ac * (vc * denom);
}

struct Surface {
    const TriMesh& mesh;
    std::vector<glm::dvec3> centre;
    std::vector<double> radius;
    explicit Surface(const TriMesh& m) : mesh(m) {
        for (const glm::ivec3& t : m.triangles) {
            const glm::dvec3 a = m.positions[std::size_t(t.x)], b = m.positions[std::size_t(t.y)],
                             c = m.positions[std::size_t(t.z)];
            const glm::dvec3 o = (a + b + c) / 3.0;
            centre.push_back(o);
            radius.push_back(std::max({glm::distance(o, a), glm::distance(o, b), glm::distance(o, c)}));
        }
    }
    // The distance from p to the surface; `hint` is the triangle nearest the previous point.
    double distance(const glm::dvec3& p, std::size_t& hint) const {
        auto exact = [&](std::size_t t) {
            const glm::ivec3 f = mesh.triangles[t];
            return glm::distance(p, nearestOnTriangle(p, mesh.positions[std::size_t(f.x)],
                                                      mesh.positions[std::size_t(f.y)],
                                                      mesh.positions[std::size_t(f.z)]));
        };
        double best = exact(hint);
        for (std::size_t t = 0; t < centre.size(); ++t) {
            if (glm::distance(p, centre[t]) - radius[t] >= best) continue;
            const double d = exact(t);
            if (d < best) {
                best = d;
                hint = t;
            }
        }
        return best;
    }
};

// Points on the mesh, each with the area it stands for.
void samplePoints(const TriMesh& m, int samples, std::vector<glm::dvec3>& points,
                  std::vector<double>& weights) {
    double total = 0;
    for (const glm::ivec3& t : m.triangles)
        total += 0.5 * glm::length(glm::cross(m.positions[std::size_t(t.y)] - m.positions[std::size_t(t.x)],
                                              m.positions[std::size_t(t.z)] - m.positions[std::size_t(t.x)]));
    std::vector<char> used(m.positions.size(), 0);
    for (const glm::ivec3& t : m.triangles)
        for (int k = 0; k < 3; ++k) used[std::size_t(t[k])] = 1;
    for (std::size_t v = 0; v < m.positions.size(); ++v)
        if (used[v]) {
            points.push_back(m.positions[v]);
            weights.push_back(0.0); // vertices count for the Hausdorff distance only
        }
    double carry = 0;
    std::size_t k = 0;
    for (const glm::ivec3& t : m.triangles) {
        const glm::dvec3 a = m.positions[std::size_t(t.x)], b = m.positions[std::size_t(t.y)],
                         c = m.positions[std::size_t(t.z)];
        const double area = 0.5 * glm::length(glm::cross(b - a, c - a));
        carry += total > 0 ? area / total * samples : 0.0;
        const int n = std::max(1, int(carry));
        carry -= n;
        for (int i = 0; i < n; ++i, ++k) {
            // The R2 sequence folded into the triangle.
            double u = std::fmod(0.5 + 0.7548776662466927 * double(k), 1.0);
            double v = std::fmod(0.5 + 0.5698402909980532 * double(k), 1.0);
            if (u + v > 1) {
                u = 1 - u;
                v = 1 - v;
            }
            points.push_back(a + u * (b - a) + v * (c - a));
            weights.push_back(area / n);
        }
    }
}

void oneWay(const TriMesh& from, const Surface& to, int samples, double& worst, double& sum,
            double& area) {
    std::vector<glm::dvec3> points;
    std::vector<double> weights;
    samplePoints(from, samples, points, weights);
    std::size_t hint = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const double d = to.distance(points[i], hint);
        worst = std::max(worst, d);
        sum += weights[i] * d * d;
        area += weights[i];
    }
}

} // namespace

MeshDistance meshDistance(const TriMesh& a, const TriMesh& b, int samples) {
    if (a.triangles.empty() || b.triangles.empty())
        throw std::invalid_argument("meshDistance: a mesh with no triangles");
    const Surface sa(a), sb(b);
    double worst = 0, sum = 0, area = 0;
    oneWay(a, sb, samples, worst, sum, area);
    oneWay(b, sa, samples, worst, sum, area);
    return {worst, area > 0 ? std::sqrt(sum / area) : 0.0};
}

double boxDiagonal(const TriMesh& mesh) {
    glm::dvec3 lo, hi;
    cg::meshBounds(mesh, lo, hi);
    return glm::distance(lo, hi);
}

} // namespace mp
