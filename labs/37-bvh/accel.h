// Lab 37-bvh (given): four spatial data structures over one triangle soup, all answering the same
// two ray queries of §37.2.1 (the closest hit, and whether anything is hit at all): a list
// (§37.5), a uniform grid (§37.7), a bounding volume hierarchy built by the surface area
// heuristic (§37.6.3) and a kd-tree (§37.6.1, §37.6.2). Your file, bvh.cpp, writes the tasks;
// query.h puts the four behind one interface.
#pragma once
#include "cg/todo.h"

#include <algorithm>
#include <cstddef>
#include <glm/common.hpp>
#include <glm/vec3.hpp>
#include <limits>
#include <optional>
#include <vector>

namespace accel {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

struct Triangle {
    glm::vec3 p0, p1, p2; // corners; both sides are hit, so the order only names b1 and b2
};
using Triangles = std::vector<Triangle>;

struct Ray {
    glm::vec3 origin{0.0f};
    glm::vec3 direction{0.0f, 0.0f, 1.0f}; // need not be unit; any component may be 0, not all
    float tMin = 0.0f;                     // a hit counts when tMin < t < tMax
    float tMax = kInfinity;
};

struct Hit {
    float t = kInfinity;  // origin + t * direction is the hit point
    int triangle = -1;    // index into the Triangles the structure was built from
    float b1 = 0, b2 = 0; // barycentric weights of p1 and p2; p0's is 1 - b1 - b2
};

// Closest: the hit of least t (two triangles hit at the same t, through a shared edge: either).
// Any: some hit with tMin < t < tMax, the first found (a shadow ray's question).
enum class Query { Closest, Any };

// What one query did: the cost the SAH predicts, counted (the heat map and the benchmark).
struct TraceStats {
    long nodesVisited = 0;    // BVH or kd-tree nodes entered, grid cells entered
    long trianglesTested = 0; // calls of intersectTriangle
};

// An axis-aligned box; the empty box (lo > hi) grows to the first point it is given.
struct Box {
    glm::vec3 lo{kInfinity}, hi{-kInfinity};
    void grow(const glm::vec3& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    void grow(const Box& b) {
        lo = glm::min(lo, b.lo);
        hi = glm::max(hi, b.hi);
    }
    bool empty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
    glm::vec3 extent() const { return empty() ? glm::vec3(0.0f) : hi - lo; }
    glm::vec3 centre() const { return 0.5f * (lo + hi); }
    // Surface area 2(xy + yz + zx): what the SAH weighs a box by (§37.6.3); 0 for the empty box.
    float area() const {
        const glm::vec3 e = extent();
        return 2.0f * (e.x * e.y + e.y * e.z + e.z * e.x);
    }
    int longestAxis() const {
        const glm::vec3 e = extent();
        return e.x >= e.y && e.x >= e.z ? 0 : (e.y >= e.z ? 1 : 2);
    }
};

inline Box boxOf(const Triangle& t) {
    Box b;
    b.grow(t.p0);
    b.grow(t.p1);
    b.grow(t.p2);
    return b;
}
inline glm::vec3 centroidOf(const Triangle& t) {
    return (t.p0 + t.p1 + t.p2) / 3.0f;
}

// A ray with what both tests need precomputed once per ray (Task 37.1): the shear that takes
// the ray to the +z axis (the watertight test) and the inverse direction (the slab test).
struct PreparedRay {
    Ray ray;
    glm::vec3 invDirection{0.0f}; // 1 / direction, componentwise; +-infinity where it is 0
    int kx = 0, ky = 1, kz = 2;   // kz: the axis of the largest |direction|; kx, ky the others
    float sx = 0, sy = 0, sz = 1; // the shear: d[kx] / d[kz], d[ky] / d[kz], 1 / d[kz]
};

// ---- Task 37.1 (lab 15's Task 15.2, §15.4.3; Woop, Benthin and Wald 2013) --------------------
PreparedRay prepareRay(const Ray& ray);
// Whether the ray hits the triangle with ray.tMin < t < tMax; if so, fills hit's t, b1, b2 (not
// its triangle). Watertight: a ray through an edge or a vertex hits at least one of the
// triangles that share it. A triangle of zero area is never hit.
bool intersectTriangle(const PreparedRay& r, const Triangle& triangle, float tMax, Hit& hit);

// ---- Task 37.2: the slab test (§37.2.1; Kay and Kajiya 1986, Williams et al. 2005) -----------
// Whether the ray meets the closed box within [ray.tMin, tMax]; if so, tEntry is where it enters
// (ray.tMin when it starts inside). A ray lying in a face's plane meets the box: it must not lose
// a triangle on that face to a NaN (0 * infinity).
bool boxEntry(const PreparedRay& r, const Box& box, float tMax, float& tEntry);

// ---- Task 37.3: the list (§37.5) -------------------------------------------------------------
std::optional<Hit> traceList(const Triangles& triangles, const Ray& ray, Query query,
                             TraceStats& stats);

// ---- Tasks 37.4 and 37.5: the uniform grid (§37.7) -------------------------------------------
constexpr int kMaxGridCellsPerAxis = 512;
constexpr float kGridDensity = 2.0f; // cells per triangle, about (§37.7.3)

struct Grid {
    Box bounds;                     // the triangles' box
    glm::ivec3 resolution{1};       // cells along x, y, z
    glm::vec3 cellSize{0.0f};       // bounds.extent() / resolution (0 along an axis of no extent)
    std::vector<int> cellStart;     // cell c = x + nx (y + ny z) holds the triangles
    std::vector<int> cellTriangles; //   cellTriangles[cellStart[c] .. cellStart[c + 1])
    Triangles triangles;            // a copy of the input
};
// Task 37.4: cells per axis for n triangles in `bounds`: cubic cells, about density * n of them
// (§37.7.3); an axis the box has no extent along gets one cell.
glm::ivec3 gridResolution(const Box& bounds, std::size_t n, float density = kGridDensity);
// Task 37.4: every triangle listed in every cell its box overlaps (§37.7.1).
Grid buildGrid(const Triangles& triangles, float density = kGridDensity);
// Task 37.5: walk the cells along the ray, nearest first (§37.7.2).
std::optional<Hit> traceGrid(const Grid& grid, const Ray& ray, Query query, TraceStats& stats);

// ---- Tasks 37.6 and 37.7: the bounding volume hierarchy (§37.6.3) ----------------------------
constexpr float kTraversalCost = 1.0f;    // SAH: the cost of visiting an inner node
constexpr float kIntersectionCost = 1.0f; // SAH: the cost of testing one triangle
constexpr int kMaxBvhDepth = 64;          // the root is depth 0; the traversal's stack holds 64

// 32 bytes, two to a 64-byte cache line; a node's children are adjacent.
struct BvhNode {
    glm::vec3 lo{0.0f};
    int offset = 0; // inner node: index of its first child (the second is offset + 1);
                    // leaf: index of its first triangle in Bvh::triangles
    glm::vec3 hi{0.0f};
    int count = 0; // leaf: how many triangles (at least 1); inner node: 0
};
static_assert(sizeof(BvhNode) == 32);

struct BuildOptions {
    int bins = 16;       // SAH candidate planes per axis: bins - 1
    int maxLeafSize = 4; // a node of more triangles is split even if a leaf would cost less
};

struct Bvh {
    std::vector<BvhNode> nodes; // nodes[0] is the root (empty for no triangles)
    Triangles triangles;        // the input reordered so each leaf's triangles are contiguous
    std::vector<int> ids;       // ids[i]: the input index of triangles[i]
};
// Task 37.6: top-down, each node split by the binned SAH over the three axes (§37.6.3).
Bvh buildBvh(const Triangles& triangles, const BuildOptions& options = {});
// Task 37.7: ordered traversal: nearer child first, a child skipped once it starts beyond the
// closest hit.
std::optional<Hit> traceBvh(const Bvh& bvh, const Ray& ray, Query query, TraceStats& stats);

// ---- Task 37.8: the kd-tree (§37.6.1, §37.6.2) -----------------------------------------------
constexpr int kMaxKdStack = 64;

struct KdNode {
    float split = 0; // inner node: the plane x[axis] = split
    int axis = 3;    // 0, 1, 2: inner node; 3: leaf
    int offset = 0;  // inner: index of the child below the plane (the one above is offset + 1);
                     // leaf: index of its first entry in KdTree::leafTriangles
    int count = 0;   // leaf: how many entries (0 for an empty leaf)
};

struct KdTree {
    Box bounds;                     // the triangles' box
    std::vector<KdNode> nodes;      // nodes[0] is the root
    std::vector<int> leafTriangles; // triangle indices, leaf by leaf; one may be in many leaves
    Triangles triangles;            // a copy of the input
};
// Task 37.8: split each node's box at its middle across its longest side.
KdTree buildKdTree(const Triangles& triangles, int maxLeafSize = 4);
// Task 37.8: front-to-back, the near side of each plane first.
std::optional<Hit> traceKdTree(const KdTree& tree, const Ray& ray, Query query, TraceStats& stats);

} // namespace accel
