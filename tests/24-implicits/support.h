// Lab 24-implicits: what the tests share: the analytic shapes and their areas and volumes,
// grids around them, the convergence order from measured errors, the exact hits of rays on
// spheres and planes, and the checks on contours and meshes. Expected values are the shapes'
// closed forms, never the solution's output.
#pragma once
#include "cg/testing.h"
#include "implicits.h"
#include "measure.h"
#include "pictures.h"
#include "scene.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace imptest {

using namespace implicits;

// A centre off the grid's symmetry, so that no test passes because of a lucky alignment.
const Vec3 kOff(0.0123, -0.031, 0.017);

// The unit sphere: area 4 pi, volume 4 pi / 3.
inline Field3 sphere(Vec3 c = kOff, double r = 1) {
    return [=](Vec3 p) { return glm::distance(p, c) - r; };
}
// The torus R = 1, r = 0.4 around z: area 4 pi^2 R r, volume 2 pi^2 R r^2 (Pappus).
constexpr double kR = 1.0, kr = 0.4;
inline Field3 torus(Vec3 c = kOff) {
    return [=](Vec3 p) {
        const Vec3 q = p - c;
        return std::hypot(std::hypot(q.x, q.y) - kR, q.z) - kr;
    };
}
const double kSphereArea = 4 * M_PI, kSphereVolume = 4 * M_PI / 3;
const double kTorusArea = 4 * M_PI * M_PI * kR * kr, kTorusVolume = 2 * M_PI * M_PI * kR * kr * kr;

// n cells across the box [-half, half] along x and y, and as many as cover [-halfZ, halfZ] in z.
inline Grid3 gridAround(const Field3& f, int n, double half, double halfZ) {
    const double h = 2 * half / n;
    const int nz = int(std::ceil(2 * halfZ / h));
    return sampleGrid(f, Vec3(-half, -half, -nz * h / 2), h, n, n, nz);
}
inline Grid3 sphereGrid(int n) {
    return gridAround(sphere(), n, 1.3, 1.3);
}
inline Grid3 torusGrid(int n) {
    return gridAround(torus(), n, 1.5, 0.55);
}

// The order p of error ~ h^p between two grids, h halved: log2(coarse / fine).
inline double order(double coarse, double fine) {
    return std::log2(coarse / fine);
}

// Every end of a contour is the start of exactly one segment and the end of exactly one: the
// contour is closed, its pieces run one way round, and no two cells put an edge's point in two
// places. Returns the number of points that break it.
inline std::size_t openEnds(const std::vector<Segment2>& s) {
    std::map<std::pair<double, double>, int> balance;
    for (const Segment2& x : s) {
        ++balance[{x.a.x, x.a.y}];
        --balance[{x.b.x, x.b.y}];
    }
    std::size_t bad = 0;
    for (const auto& [p, b] : balance)
        if (b != 0) ++bad;
    return bad;
}
inline double length(const std::vector<Segment2>& s) {
    double sum = 0;
    for (const Segment2& x : s)
        sum += glm::distance(x.a, x.b);
    return sum;
}
// The signed area the contour encloses (the shoelace sum): positive when it runs
// counter-clockwise around the inside.
inline double signedArea(const std::vector<Segment2>& s) {
    double sum = 0;
    for (const Segment2& x : s)
        sum += (x.a.x * x.b.y - x.a.y * x.b.x) / 2;
    return sum;
}

inline bool finite(const cg::TriMesh& m) {
    for (const Vec3& p : m.positions)
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return false;
    return true;
}

// The nearer hit of a ray on the sphere |p - c| = r (infinity if it misses).
inline double sphereHit(const Ray& ray, Vec3 c, double r) {
    const Vec3 o = ray.origin - c;
    const double b = glm::dot(o, ray.direction), q = glm::dot(o, o) - r * r, d = b * b - q;
    return d < 0 ? INFINITY : -b - std::sqrt(d);
}

// The default scene and a small torus scene, from the lab's data files.
inline Scene dataScene(const std::string& name) {
    return readScene(std::string(CG_LAB_DATA_DIR) + "/" + name);
}

constexpr int kPictureSize = 160;

constexpr const char* kMeshHint =
    "Compare output.png with reference.png. Blue patches: triangles facing inwards (the loops' "
    "direction, Task 24.2) or holes you see through to the back side (a face decided "
    "differently by its two cells, §24.6.1). Facets in the wrong place: the edge crossing "
    "(Task 24.1).";
constexpr const char* kTracedHint =
    "Compare output.png with reference.png. Blue where it should be orange: normals pointing "
    "inwards (Task 24.4, §24.3). Holes or speckles: the march stepping over the surface or "
    "stopping short (Task 24.5, §24.9). A lumpier or slimmer shape: the blobby sum or the "
    "smooth union (Task 24.3, §24.5).";

} // namespace imptest
