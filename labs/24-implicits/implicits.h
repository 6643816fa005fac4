// Lab 24-implicits: implicit curves and surfaces (book chapter 24, §24.2-24.9).
//
// A shape given by a function f: the points where f = 0. You write marching squares, which turns
// samples of f(x, y) on a grid into line segments (§24.2, §24.4.1), marching cubes, which turns
// samples of f(x, y, z) into a closed triangle mesh (§24.6, §24.6.1), blobby sums and smooth
// unions that build fields from simple pieces (§24.5), the gradient that gives the surface's
// normals (§24.3), and sphere tracing with root refinement, which finds where a ray meets f = 0
// without any mesh (§24.9). You write them in implicits.cpp; the given driver reads a field file
// and draws a slice's contour, the marched mesh and the sphere-traced surface.
//
// Conventions (every test depends on them):
//   - inside is f < 0; f >= 0 is outside, 0 included (inside() below), everywhere: in the
//     corner cases of both marching algorithms, in the march along a ray, in the refinement;
//   - a grid's values sit at its lattice points origin + spacing * (i, j[, k]), x fastest;
//   - the crossing on a grid edge is computed from its lower end (smaller coordinate) to its
//     upper end, so that every cell around the edge gets the same point, bit for bit;
//   - contour segments run with the inside on their left (counter-clockwise around an inside
//     region); mesh triangles are counter-clockwise seen from outside (f > 0), so their normals
//     (b - a) x (c - a) point the way f grows.
//
// This header is given: read it, don't edit it.
#pragma once
#include "cg/error.h"
#include "cg/mesh.h"
#include "cg/todo.h" // CG_TODO, in the starter

#include <array>
#include <cstddef>
#include <functional>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

namespace implicits {

using Vec2 = glm::dvec2;
using Vec3 = glm::dvec3;
using Field2 = std::function<double(Vec2)>;
using Field3 = std::function<double(Vec3)>;

// The one sign convention: a point is inside when f < 0, and f = 0 counts as outside. A grid
// value of exactly 0 is then never "on" the curve: it is an outside corner, and the crossing on
// an edge from an inside corner to it is the corner itself (t = 1). Deciding 0 one way in one
// place and another way elsewhere is how a mesh cracks.
inline bool inside(double f) {
    return f < 0;
}

// ---------------------------------------------------------------- grids (given)

// Samples of a 2D field at the lattice points origin + spacing (i, j), 0 <= i <= nx, 0 <= j <= ny.
struct Grid2 {
    Vec2 origin{0.0};
    double spacing = 1;
    int nx = 0, ny = 0;         // cells along x and y
    std::vector<double> values; // (nx + 1) (ny + 1), x fastest
    double at(int i, int j) const { return values[std::size_t(i + (nx + 1) * j)]; }
    Vec2 point(int i, int j) const { return origin + spacing * Vec2(i, j); }
};

// Samples of a 3D field at origin + spacing (i, j, k), 0 <= i <= nx, ..., x fastest then y.
struct Grid3 {
    Vec3 origin{0.0};
    double spacing = 1;
    int nx = 0, ny = 0, nz = 0; // cells along x, y and z
    std::vector<double> values; // (nx + 1) (ny + 1) (nz + 1)
    std::size_t index(int i, int j, int k) const {
        return std::size_t(i) + std::size_t(nx + 1) * (std::size_t(j) + std::size_t(ny + 1) * k);
    }
    double at(int i, int j, int k) const { return values[index(i, j, k)]; }
    Vec3 point(int i, int j, int k) const { return origin + spacing * Vec3(i, j, k); }
};

// The most cells a grid may have along one axis (the driver's --resolution stops here too).
constexpr int kMaxCells = 512;

// Why a grid cannot be marched ("values holds 10 numbers, not 12", "spacing must be > 0", "a
// value is NaN"), or empty if it can. Each task that takes a grid refuses one with it.
std::string gridProblem(const Grid2& grid);
std::string gridProblem(const Grid3& grid);

// f at every lattice point of the box from lo with `cells` cells of `spacing` along each axis.
Grid2 sampleGrid(const Field2& f, Vec2 lo, double spacing, int nx, int ny);
Grid3 sampleGrid(const Field3& f, Vec3 lo, double spacing, int nx, int ny, int nz);

// ---------------------------------------------------------------- Task 24.1: marching squares

// Task 24.1 (§24.4.1): where the linear interpolant between the values a (at 0) and b (at 1)
// is 0: t = a / (a - b). Only asked for when a and b are on opposite sides (inside(a) !=
// inside(b)), so a != b; t is then in [0, 1] (t = 1 when b = 0).
double edgeCrossing(double a, double b);

// One cell's corners, counter-clockwise: 0 at (0, 0), 1 at (1, 0), 2 at (1, 1), 3 at (0, 1).
// Edge m joins corner m to corner (m + 1) % 4. A segment runs from a point on edge `from` to a
// point on edge `to`, with the inside on its left.
struct CellSegment {
    int from, to; // edge numbers, 0 ... 3
};
struct CellSegments {
    int count = 0; // 0, 1 or 2
    std::array<CellSegment, 2> segments{};
};

// Task 24.1 (§24.2, §24.4.1): the segments of one cell of marching squares, from the values f at
// its corners (in the order above) and `centre`, the value that decides a saddle. A corner is
// inside when inside(f[m]); an edge is crossed when its two corners differ. No corner inside or
// all four: no segment. A saddle (0 and 2 on one side, 1 and 3 on the other) has four crossed
// edges and two segments: when inside(centre), the inside corners are joined through the cell
// (the segments cut off the two outside corners); otherwise each inside corner is cut off on its
// own. The callers pass the mean of the four values (the bilinear interpolant at the cell's
// centre), which depends on the four values alone: two cells that share those values (two cubes
// sharing a face, in Task 24.2) decide the same way.
CellSegments squareSegments(const std::array<double, 4>& f, double centre);

// A piece of the contour, with the inside on its left.
struct Segment2 {
    Vec2 a, b;
};

// Task 24.1 (§24.2): the contour f = 0 of the grid: every cell's segments (squareSegments with
// the cell's mean as its centre), each end on its edge at edgeCrossing from the edge's lower
// end. Cells in order of j, then i; a cell's segments in squareSegments' order. Throws
// cg::InputError with gridProblem() when the grid cannot be marched.
std::vector<Segment2> marchingSquares(const Grid2& grid);

// ---------------------------------------------------------------- Task 24.2: marching cubes

// A cell of a Grid3: corner c (0 ... 7) sits at offset (c & 1, (c >> 1) & 1, (c >> 2) & 1) from
// the cell's lowest lattice point. Each face lists its four corners counter-clockwise as seen
// from the cell's centre, looking out through the face; face edge m joins its corners m and
// m + 1 (mod 4), as in a cell of marching squares. With this order the faces' segments (inside
// on their left, seen from the centre) chain into loops whose fans (p_0, p_k, p_{k+1}) face
// outwards. Faces: x = 0, x = 1, y = 0, y = 1, z = 0, z = 1.
constexpr std::array<std::array<int, 4>, 6> kCellFaces = {{
    {0, 2, 6, 4},
    {1, 5, 7, 3},
    {0, 4, 5, 1},
    {2, 3, 7, 6},
    {0, 1, 3, 2},
    {4, 6, 7, 5},
}};

// Task 24.2 (§24.6, §24.6.1): the mesh of f = 0 by marching cubes. Per cell: for each face, the
// face's segments from squareSegments (its four values, their mean as the centre); every
// segment joins two crossed edges of the cell, and each crossed edge ends one segment and starts
// another, so they chain into closed loops; a loop of m points p_0 ... p_{m-1} becomes the m - 2
// triangles (p_0, p_k, p_{k+1}). One vertex per crossed grid edge, shared by every cell around
// it, at its lower end + edgeCrossing(f_lower, f_upper) (upper - lower). Every edge of the
// result is then shared by exactly two triangles, except where the surface leaves the grid.
// Triangles may have zero area (values of exactly 0). Throws cg::InputError with gridProblem().
cg::TriMesh marchingCubes(const Grid3& grid);

// ---------------------------------------------------------------- Task 24.3: blobby sums

// A blob: the falloff of radius `radius` around `centre`, scaled by `weight` (negative carves).
struct Blob {
    Vec3 centre{0.0};
    double radius = 1; // > 0: the blob reaches no farther
    double weight = 1;
};

// The largest slope of blobFalloff(r, 1) in r: at r = 1/sqrt(5), 6 r (1 - r^2)^2 = 96 / (25
// sqrt 5). A blob changes by at most |weight| times this over radius per unit of distance.
constexpr double kFalloffSlope = 1.7173257641292852;

// Task 24.3 (§24.5): the blob's falloff at distance r from its centre: (1 - (r / R)^2)^3 for
// r < R, 0 beyond: 1 at the centre and 0, with zero slope, at R, whatever R is. Throws
// cg::InputError when radius is not > 0.
double blobFalloff(double distance, double radius);

// Task 24.3 (§24.5): the blobby field: threshold minus the sum of weight * blobFalloff over the
// blobs. Inside (f < 0) where the blobs add up to more than the threshold.
double blobbyField(const std::vector<Blob>& blobs, double threshold, Vec3 p);

// Task 24.3 (§24.5): the smooth union of two fields' values with blending radius k >= 0:
// h = max(k - |a - b|, 0) / k, then min(a, b) - h^2 k / 4. It is min(a, b) where the two differ
// by k or more, min - k / 4 where they agree, and never above the min. k = 0 is the plain union
// min(a, b). Throws cg::InputError when k < 0 or k is NaN.
double smoothUnion(double a, double b, double k);

// ---------------------------------------------------------------- Task 24.4: normals

// Task 24.4 (§24.3): the gradient of f at p by central differences with step h:
// ((f(p + h x) - f(p - h x)) / 2h, the same along y, along z). Throws cg::InputError unless h > 0.
Vec3 gradient(const Field3& f, Vec3 p, double h);

// Task 24.4 (§24.3): the surface's unit normal at p, the gradient normalized: it points out,
// the way f grows. Where the gradient is 0 (a centre of symmetry) there is no normal: (0, 0, 0).
Vec3 surfaceNormal(const Field3& f, Vec3 p, double h);

// ---------------------------------------------------------------- Tasks 24.5, 24.6: tracing

struct Ray {
    Vec3 origin{0.0};
    Vec3 direction{0.0, 0.0, -1.0}; // unit length
};

struct TraceOptions {
    double lipschitz = 1;  // L: |f(p) - f(q)| <= L |p - q| everywhere along the ray
    double minStep = 1e-4; // the shortest step: features thinner than this may be stepped over
    double tMax = 100;     // give up past this distance
    int maxSteps = 10000;  // and after this many steps
};

// What the march found: a bracket [tBefore, tAfter] with f >= 0 at tBefore and f < 0 at tAfter.
struct March {
    bool crossed = false;
    double tBefore = 0, tAfter = 0;
    int steps = 0; // evaluations of f after the one at the origin
};

// Task 24.5 (§24.9): sphere tracing. From t = 0: with d = f(origin + t direction) >= 0, no
// surface is nearer than d / L, so step to t + max(d / L, minStep) and look again. Stop with
// crossed = true at the first t where f < 0 (tBefore the t before it, tAfter that t); with
// crossed = false when the next t would pass tMax or after maxSteps steps. A ray that starts
// inside (f(origin) < 0) is crossed at once: tBefore = tAfter = 0, 0 steps. Throws
// cg::InputError unless lipschitz > 0, minStep > 0 and tMax >= 0 (NaN refused).
March sphereTrace(const Field3& f, const Ray& ray, const TraceOptions& options);

// Task 24.6 (§24.9): the root inside the bracket, by bisection: keep f >= 0 at the low end and
// f < 0 at the high end, halve until the bracket is no wider than `tolerance` (or can shrink no
// more in double), and return its midpoint. Throws cg::InputError unless tBefore <= tAfter and
// tolerance > 0.
double refineRoot(const Field3& f, const Ray& ray, double tBefore, double tAfter, double tolerance);

// A ray's hit: the march and its refinement together (given).
struct Hit {
    bool hit = false;
    double t = 0;
    int steps = 0; // the march's
};
constexpr double kRootTolerance = 1e-10;
inline Hit traceSurface(const Field3& f, const Ray& ray, const TraceOptions& options) {
    const March m = sphereTrace(f, ray, options);
    if (!m.crossed) return {false, 0, m.steps};
    return {true, refineRoot(f, ray, m.tBefore, m.tAfter, kRootTolerance), m.steps};
}

} // namespace implicits
