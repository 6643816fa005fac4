// Lab 24-implicits: your file. Book chapter 24, "Implicit Representations of Shape" (§24.2-24.9).
//
// Tasks, in order (handouts/24-implicits.md has the details and the pictures):
//   24.1 squareSegments, marchingSquares   the contour of a sampled 2D field
//   24.2 marchingCubes                     the closed mesh of a sampled 3D field
//   24.3 blobFalloff, blobbyField, smoothUnion   fields built from pieces
//   24.4 gradient, surfaceNormal           normals from the gradient
//   24.5 sphereTrace                       march along a ray in safe steps
//   24.6 refineRoot                        bisect the bracket the march found
//
// Each CG_TODO throws "not implemented" until you replace it with your code.
#include "implicits.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <string>
#include <vector>

namespace implicits {

// Task 24.1 (§24.4.1): the zero of the line from (0, a) to (1, b).
double edgeCrossing(double a, double b) {
    return a / (a - b); // a and b on opposite sides: a - b != 0, and t in [0, 1]
}

// Task 24.1 (§24.2): which crossed edges to join, inside on the left; a saddle by `centre`.
CellSegments squareSegments(const std::array<double, 4>& f, double centre) {
    CellSegments out;
    int mask = 0;
    for (int m = 0; m < 4; ++m)
        if (inside(f[std::size_t(m)])) mask |= 1 << m;
    auto add = [&](int from, int to) { out.segments[std::size_t(out.count++)] = {from, to}; };
    // Edge m leaves corner m. Walking counter-clockwise around the cell, a run of inside corners
    // is entered on one edge and left on another; the segment goes back from the edge where the
    // walk leaves to the one where it entered, so that the inside is on its left.
    if (mask == 0b0101 || mask == 0b1010) {
        const int a = mask == 0b0101 ? 0 : 1; // the inside corners are a and a + 2
        if (inside(centre)) {
            // Joined: the two outside corners a + 1 and a + 3 are cut off.
            add(a, (a + 1) % 4);
            add((a + 2) % 4, (a + 3) % 4);
        } else {
            // Separate: each inside corner is cut off.
            add(a, (a + 3) % 4);
            add((a + 2) % 4, (a + 1) % 4);
        }
        return out;
    }
    for (int m = 0; m < 4; ++m) {
        const bool here = inside(f[std::size_t(m)]), prev = inside(f[std::size_t((m + 3) % 4)]);
        if (here && !prev) {
            // The run of inside corners starts at m: entered on edge m - 1, left on the edge
            // after the run's last corner.
            int last = m;
            while (inside(f[std::size_t((last + 1) % 4)]))
                last = (last + 1) % 4;
            add(last, (m + 3) % 4);
        }
    }
    return out;
}

// Task 24.1 (§24.2): each cell's segments, ends on the edges from their lower corners.
std::vector<Segment2> marchingSquares(const Grid2& grid) {
    if (const std::string why = gridProblem(grid); !why.empty())
        throw cg::InputError("marchingSquares: " + why);
    std::vector<Segment2> out;
    // The corners of cell (i, j) counter-clockwise, as lattice offsets.
    const int di[4] = {0, 1, 1, 0}, dj[4] = {0, 0, 1, 1};
    for (int j = 0; j < grid.ny; ++j)
        for (int i = 0; i < grid.nx; ++i) {
            std::array<double, 4> f;
            for (int m = 0; m < 4; ++m)
                f[std::size_t(m)] = grid.at(i + di[m], j + dj[m]);
            const CellSegments s = squareSegments(f, (f[0] + f[1] + f[2] + f[3]) / 4);
            auto onEdge = [&](int m) {
                int a = m, b = (m + 1) % 4;
                // Edges 0 and 1 run upward in x or y; edges 2 and 3 run downward: swap them.
                if (m >= 2) std::swap(a, b);
                const Vec2 pa = grid.point(i + di[a], j + dj[a]),
                           pb = grid.point(i + di[b], j + dj[b]);
                return pa + edgeCrossing(f[std::size_t(a)], f[std::size_t(b)]) * (pb - pa);
            };
            for (int k = 0; k < s.count; ++k)
                out.push_back({onEdge(s.segments[std::size_t(k)].from),
                               onEdge(s.segments[std::size_t(k)].to)});
        }
    return out;
}

// Task 24.2 (§24.6.1): faces to loops, loops to fans, one vertex per crossed grid edge.
cg::TriMesh marchingCubes(const Grid3& grid) {
    if (const std::string why = gridProblem(grid); !why.empty())
        throw cg::InputError("marchingCubes: " + why);
    cg::TriMesh mesh;
    // The vertex on each grid edge, by 3 * (its lower lattice point) + its axis; -1: none yet.
    std::vector<int> vertexOnEdge(3 * grid.values.size(), -1);
    for (int k = 0; k < grid.nz; ++k)
        for (int j = 0; j < grid.ny; ++j)
            for (int i = 0; i < grid.nx; ++i) {
                double f[8];
                for (int c = 0; c < 8; ++c)
                    f[c] = grid.at(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
                // The vertex on the cell edge between corners a and b (they differ in one bit).
                auto vertex = [&](int a, int b) {
                    if (a > b) std::swap(a, b); // a is the lower end
                    const int axis = (b ^ a) == 1 ? 0 : (b ^ a) == 2 ? 1 : 2;
                    const int ia = i + (a & 1), ja = j + ((a >> 1) & 1), ka = k + ((a >> 2) & 1);
                    int& v = vertexOnEdge[3 * grid.index(ia, ja, ka) + std::size_t(axis)];
                    if (v < 0) {
                        const Vec3 pa = grid.point(ia, ja, ka);
                        const Vec3 pb =
                            grid.point(i + (b & 1), j + ((b >> 1) & 1), k + ((b >> 2) & 1));
                        v = int(mesh.positions.size());
                        mesh.positions.push_back(pa + edgeCrossing(f[a], f[b]) * (pb - pa));
                    }
                    return v;
                };
                // The faces' segments as vertex pairs; a loop goes on from each segment to the
                // one that starts where it ends.
                int from[12], to[12], count = 0;
                for (const auto& face : kCellFaces) {
                    const std::array<double, 4> fv = {f[face[0]], f[face[1]], f[face[2]],
                                                      f[face[3]]};
                    const CellSegments s = squareSegments(fv, (fv[0] + fv[1] + fv[2] + fv[3]) / 4);
                    for (int n = 0; n < s.count; ++n) {
                        const CellSegment seg = s.segments[std::size_t(n)];
                        from[count] = vertex(face[std::size_t(seg.from)],
                                             face[std::size_t(seg.from + 1) % 4]);
                        to[count] =
                            vertex(face[std::size_t(seg.to)], face[std::size_t(seg.to + 1) % 4]);
                        ++count;
                    }
                }
                bool used[12] = {};
                for (int s = 0; s < count; ++s) {
                    if (used[s]) continue;
                    std::vector<int> loop;
                    int at = s;
                    while (!used[at]) {
                        used[at] = true;
                        loop.push_back(from[at]);
                        int next = -1;
                        for (int n = 0; n < count; ++n)
                            if (!used[n] && from[n] == to[at]) next = n;
                        if (next < 0) break;
                        at = next;
                    }
                    for (std::size_t m = 1; m + 1 < loop.size(); ++m)
                        mesh.triangles.push_back({loop[0], loop[m], loop[m + 1]});
                }
            }
    return mesh;
}

// Task 24.3 (§24.5): (1 - (r / R)^2)^3 inside the radius.
double blobFalloff(double distance, double radius) {
    if (!(radius > 0))
        throw cg::InputError("blobFalloff: a blob's radius must be > 0, not " +
                             std::to_string(radius));
    const double x = distance / radius;
    if (!(x < 1)) return 0.0;
    const double s = 1 - x * x;
    return s * s * s;
}

// Task 24.3 (§24.5): threshold minus the weighted falloffs.
double blobbyField(const std::vector<Blob>& blobs, double threshold, Vec3 p) {
    double sum = 0;
    for (const Blob& b : blobs)
        sum += b.weight * blobFalloff(glm::distance(p, b.centre), b.radius);
    return threshold - sum;
}

// Task 24.3 (§24.5): the polynomial smooth minimum.
double smoothUnion(double a, double b, double k) {
    if (!(k >= 0))
        throw cg::InputError("smoothUnion: the blending radius k must be >= 0, not " +
                             std::to_string(k));
    if (k == 0) return std::min(a, b);
    const double h = std::max(k - std::fabs(a - b), 0.0) / k;
    return std::min(a, b) - h * h * k / 4;
}

// Task 24.4 (§24.3): central differences along each axis.
Vec3 gradient(const Field3& f, Vec3 p, double h) {
    if (!(h > 0))
        throw cg::InputError("gradient: the difference step must be > 0, not " + std::to_string(h));
    const Vec3 x(h, 0, 0), y(0, h, 0), z(0, 0, h);
    return Vec3(f(p + x) - f(p - x), f(p + y) - f(p - y), f(p + z) - f(p - z)) / (2 * h);
}

// Task 24.4 (§24.3): the gradient made unit; none where it vanishes.
Vec3 surfaceNormal(const Field3& f, Vec3 p, double h) {
    const Vec3 g = gradient(f, p, h);
    const double length = glm::length(g);
    return length > 0 ? g / length : Vec3(0.0);
}

// Task 24.5 (§24.9): step by d / L (at least minStep) until f < 0.
March sphereTrace(const Field3& f, const Ray& ray, const TraceOptions& options) {
    if (!(options.lipschitz > 0) || !(options.minStep > 0) || !(options.tMax >= 0))
        throw cg::InputError("sphereTrace: needs lipschitz > 0, minStep > 0 and tMax >= 0");
    March m;
    double t = 0, d = f(ray.origin);
    if (inside(d)) {
        m.crossed = true;
        return m;
    }
    while (m.steps < options.maxSteps) {
        const double next = t + std::max(d / options.lipschitz, options.minStep);
        if (next > options.tMax) break;
        d = f(ray.origin + next * ray.direction);
        ++m.steps;
        if (inside(d)) {
            m.crossed = true;
            m.tBefore = t;
            m.tAfter = next;
            return m;
        }
        t = next;
    }
    return m;
}

// Task 24.6 (§24.9): bisection, outside at the low end, inside at the high end.
double refineRoot(const Field3& f, const Ray& ray, double tBefore, double tAfter,
                  double tolerance) {
    if (!(tBefore <= tAfter) || !(tolerance > 0))
        throw cg::InputError("refineRoot: needs tBefore <= tAfter and tolerance > 0");
    double lo = tBefore, hi = tAfter;
    while (hi - lo > tolerance) {
        const double mid = lo + (hi - lo) / 2;
        if (mid <= lo || mid >= hi) break; // no double between them
        if (inside(f(ray.origin + mid * ray.direction)))
            hi = mid;
        else
            lo = mid;
    }
    return lo + (hi - lo) / 2;
}

} // namespace implicits
