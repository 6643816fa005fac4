// Lab 37-bvh: your file. Book chapter 37, "Spatial Data Structures" (§37.2, §37.5-37.7).
//
// Tasks, in order (handouts/37-bvh.md has the details and the pictures):
//   37.1 intersectTriangle   the watertight ray-triangle test, its per-ray shear in prepareRay
//   37.2 boxEntry            the slab test, safe for rays parallel to a face
//   37.3 traceList           the list: every triangle, closest hit and any hit
//   37.4 buildGrid           the grid's resolution and its cells' triangle lists
//   37.5 traceGrid           walking the grid's cells along the ray
//   37.6 buildBvh            the binned surface-area-heuristic build
//   37.7 traceBvh            ordered traversal of the hierarchy
//   37.8 buildKdTree         a kd-tree of middle splits, and its front-to-back traversal
//
// Each CG_TODO throws "not implemented" until you replace it with your code.
#include "accel.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <utility>
#include <vector>

namespace accel {

// Task 37.1 (§15.4.3; Woop, Benthin and Wald 2013): kz is the axis of the largest |d|, kx and
// ky follow it (swapped when d[kz] < 0, which keeps the winding); the shear takes d to +z.
PreparedRay prepareRay(const Ray& ray) {
    CG_TODO("Task 37.1: the inverse direction, kz the axis of the largest |d|, the shear to +z");
}

// Task 37.1: corners relative to the origin, sheared; U, V, W are the signed areas the ray cuts
// the triangle into, recomputed in double when one is exactly 0 (the edge case that decides
// which of two neighbours is hit).
bool intersectTriangle(const PreparedRay& r, const Triangle& triangle, float tMax, Hit& hit) {
    CG_TODO("Task 37.1: shear the corners, signed areas U V W (in double when one is 0), t");
}

// Task 37.2 (§37.2.1): per axis, the parameters where the ray crosses the two planes; the box is
// met where all three intervals overlap [tMin, tMax]. A ray in a face's plane gives 0 * inf =
// NaN: the comparisons are written so a NaN leaves the interval as it was. The far end is
// widened by 2 gamma(3) (Ize 2013) so rounding never loses a box the ray grazes.
bool boxEntry(const PreparedRay& r, const Box& box, float tMax, float& tEntry) {
    CG_TODO("Task 37.2: the three slabs' intervals intersected, a NaN leaving them as they were");
}

// Task 37.3 (§37.5): every triangle; the closest query shrinks tMax to the best hit so far, the
// any query stops at the first hit inside (tMin, tMax).
std::optional<Hit> traceList(const Triangles& triangles, const Ray& ray, Query query,
                             TraceStats& stats) {
    CG_TODO("Task 37.3: test every triangle; closest shrinks tMax, any stops at the first hit");
}

// Task 37.4 (§37.7.3): cubic cells of side s with prod(extent / s) = density * n over the axes
// that have an extent: s is a k-th root, k the number of such axes (3: a cube root).
glm::ivec3 gridResolution(const Box& bounds, std::size_t n, float density) {
    CG_TODO("Task 37.4: cubic cells, about density * n of them, 1 along an axis of no extent");
}

// Task 37.4 (§37.7.1): two passes over the triangles' cell ranges, counting and then filling,
// so the lists sit end to end. A box is widened by a millionth of a cell before it is binned:
// a triangle on a cell wall is listed on both sides.
Grid buildGrid(const Triangles& triangles, float density) {
    CG_TODO("Task 37.4: count, then fill, each cell's triangles from their boxes");
}

// Task 37.5 (§37.7.2): the cell where the ray enters, then one step at a time across the wall
// it meets first (Amanatides and Woo 1987). A hit may lie beyond the current cell (its triangle
// reaches further): the walk stops only when the next wall is past the closest hit.
std::optional<Hit> traceGrid(const Grid& grid, const Ray& ray, Query query, TraceStats& stats) {
    CG_TODO("Task 37.5: the entry cell, then step across the nearest wall until past the hit");
}

// Task 37.6 (§37.6.3): per node, the centroids binned along each axis; the sweep from both ends
// gives every plane's cost kT + (A_L N_L + A_R N_R) / A kI, the parent's area A making it
// comparable with the leaf's N kI. The cheapest plane splits, unless a leaf costs no more and
// is small enough. Coincident centroids cannot be binned: they split at the middle index.
Bvh buildBvh(const Triangles& triangles, const BuildOptions& options) {
    CG_TODO("Task 37.6: split each node at the binned SAH's cheapest plane, or make a leaf");
}

// Task 37.7 (§37.6.3): a stack of nodes still to visit with the t where the ray enters each;
// of two children the nearer is visited first, and a node is skipped when it starts beyond the
// closest hit found so far.
std::optional<Hit> traceBvh(const Bvh& bvh, const Ray& ray, Query query, TraceStats& stats) {
    CG_TODO("Task 37.7: nearer child first, skip nodes that start beyond the closest hit");
}

// Task 37.8 (§37.6.2): the node's box cut in half across its longest side; a triangle goes to
// each side its box reaches (both, when it straddles the plane). Stops at maxLeafSize, at the
// depth 8 + 1.3 log2 n (pbrt's rule), or when more than half the triangles would go to both
// sides (the plane separates too little to pay for the copies).
KdTree buildKdTree(const Triangles& triangles, int maxLeafSize) {
    CG_TODO("Task 37.8: middle splits across the longest side, straddlers on both sides");
}

// Task 37.8 (§37.6.1): the interval [t0, t1] of the ray in the node; the plane's t cuts it into
// the near child's part and the far child's; the far part waits on a stack. A leaf's hit beyond
// its own interval may be beaten in a later leaf: the walk ends only when the next interval
// starts beyond the closest hit.
std::optional<Hit> traceKdTree(const KdTree& tree, const Ray& ray, Query query, TraceStats& stats) {
    CG_TODO("Task 37.8: near side of each plane first, the far part on a stack");
}

} // namespace accel
