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
    PreparedRay r;
    r.ray = ray;
    const glm::vec3 d = ray.direction;
    r.invDirection = 1.0f / d; // IEEE: 1 / +-0 is +-infinity
    const glm::vec3 a = glm::abs(d);
    r.kz = a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
    r.kx = (r.kz + 1) % 3;
    r.ky = (r.kx + 1) % 3;
    if (d[r.kz] < 0) std::swap(r.kx, r.ky);
    r.sx = d[r.kx] / d[r.kz];
    r.sy = d[r.ky] / d[r.kz];
    r.sz = 1.0f / d[r.kz];
    return r;
}

// Task 37.1: corners relative to the origin, sheared; U, V, W are the signed areas the ray cuts
// the triangle into, recomputed in double when one is exactly 0 (the edge case that decides
// which of two neighbours is hit).
bool intersectTriangle(const PreparedRay& r, const Triangle& triangle, float tMax, Hit& hit) {
    const glm::vec3 a3 = triangle.p0 - r.ray.origin;
    const glm::vec3 b3 = triangle.p1 - r.ray.origin;
    const glm::vec3 c3 = triangle.p2 - r.ray.origin;
    // Components by a run-time axis through a pointer: glm's operator[] is a switch.
    const float *A = &a3.x, *B = &b3.x, *C = &c3.x;
    const float ax = A[r.kx] - r.sx * A[r.kz], ay = A[r.ky] - r.sy * A[r.kz];
    const float bx = B[r.kx] - r.sx * B[r.kz], by = B[r.ky] - r.sy * B[r.kz];
    const float cx = C[r.kx] - r.sx * C[r.kz], cy = C[r.ky] - r.sy * C[r.kz];
    float u = cx * by - cy * bx; // weight of p0: the edge p1 p2 seen from the ray
    float v = ax * cy - ay * cx; // weight of p1
    float w = bx * ay - by * ax; // weight of p2
    if (u == 0.0f || v == 0.0f || w == 0.0f) {
        u = float(double(cx) * double(by) - double(cy) * double(bx));
        v = float(double(ax) * double(cy) - double(ay) * double(cx));
        w = float(double(bx) * double(ay) - double(by) * double(ax));
    }
    if ((u < 0 || v < 0 || w < 0) && (u > 0 || v > 0 || w > 0)) return false; // outside an edge
    const float det = u + v + w;
    if (det == 0.0f) return false; // zero area, or seen edge-on
    const float t = (u * r.sz * A[r.kz] + v * r.sz * B[r.kz] + w * r.sz * C[r.kz]) / det;
    if (!(t > r.ray.tMin && t < tMax)) return false;
    hit.t = t;
    hit.b1 = v / det;
    hit.b2 = w / det;
    return true;
}

// Task 37.2 (§37.2.1): per axis, the parameters where the ray crosses the two planes; the box is
// met where all three intervals overlap [tMin, tMax]. A ray in a face's plane gives 0 * inf =
// NaN: the comparisons are written so a NaN leaves the interval as it was. The far end is
// widened by 2 gamma(3) (Ize 2013) so rounding never loses a box the ray grazes.
bool boxEntry(const PreparedRay& r, const Box& box, float tMax, float& tEntry) {
    constexpr float kWiden = 1.0f + 2.0f * (3.0f * 0x1p-24f) / (1.0f - 3.0f * 0x1p-24f);
    float t0 = r.ray.tMin, t1 = tMax;
    for (int a = 0; a < 3; ++a) {
        // A negative direction meets the hi plane first (-0 too: its inverse is -infinity).
        const bool back = std::signbit(r.invDirection[a]);
        const float tNear = ((back ? box.hi[a] : box.lo[a]) - r.ray.origin[a]) * r.invDirection[a];
        const float tFar =
            ((back ? box.lo[a] : box.hi[a]) - r.ray.origin[a]) * r.invDirection[a] * kWiden;
        t0 = tNear > t0 ? tNear : t0; // NaN: false, t0 stays
        t1 = tFar < t1 ? tFar : t1;
    }
    tEntry = t0;
    return t0 <= t1;
}

// Task 37.3 (§37.5): every triangle; the closest query shrinks tMax to the best hit so far, the
// any query stops at the first hit inside (tMin, tMax).
std::optional<Hit> traceList(const Triangles& triangles, const Ray& ray, Query query,
                             TraceStats& stats) {
    const PreparedRay r = prepareRay(ray);
    std::optional<Hit> best;
    float tMax = ray.tMax;
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        Hit h;
        ++stats.trianglesTested;
        if (!intersectTriangle(r, triangles[i], tMax, h)) continue;
        h.triangle = int(i);
        best = h;
        if (query == Query::Any) return best;
        tMax = h.t;
    }
    return best;
}

// Task 37.4 (§37.7.3): cubic cells of side s with prod(extent / s) = density * n over the axes
// that have an extent: s is a k-th root, k the number of such axes (3: a cube root).
glm::ivec3 gridResolution(const Box& bounds, std::size_t n, float density) {
    const glm::vec3 e = bounds.extent();
    double volume = 1;
    int axes = 0;
    for (int a = 0; a < 3; ++a)
        if (e[a] > 0) {
            volume *= e[a];
            ++axes;
        }
    if (n == 0 || axes == 0) return glm::ivec3(1);
    const double side = std::pow(volume / (double(density) * double(n)), 1.0 / axes);
    glm::ivec3 res(1);
    for (int a = 0; a < 3; ++a)
        if (e[a] > 0)
            res[a] = int(std::clamp(std::ceil(e[a] / side), 1.0, double(kMaxGridCellsPerAxis)));
    return res;
}

// Task 37.4 (§37.7.1): two passes over the triangles' cell ranges, counting and then filling,
// so the lists sit end to end. A box is widened by a millionth of a cell before it is binned:
// a triangle on a cell wall is listed on both sides.
Grid buildGrid(const Triangles& triangles, float density) {
    Grid g;
    g.triangles = triangles;
    for (const Triangle& t : triangles)
        g.bounds.grow(boxOf(t));
    g.resolution = gridResolution(g.bounds, triangles.size(), density);
    g.cellSize = g.bounds.extent() / glm::vec3(g.resolution);
    const glm::ivec3 n = g.resolution;
    const std::size_t cells = std::size_t(n.x) * std::size_t(n.y) * std::size_t(n.z);
    auto cellRange = [&](const Triangle& t, glm::ivec3& c0, glm::ivec3& c1) {
        const Box b = boxOf(t);
        for (int a = 0; a < 3; ++a) {
            if (!(g.cellSize[a] > 0)) {
                c0[a] = c1[a] = 0;
                continue;
            }
            const float slack = 1e-6f;
            const float lo = (b.lo[a] - g.bounds.lo[a]) / g.cellSize[a] - slack;
            const float hi = (b.hi[a] - g.bounds.lo[a]) / g.cellSize[a] + slack;
            c0[a] = std::clamp(int(std::floor(lo)), 0, n[a] - 1);
            c1[a] = std::clamp(int(std::floor(hi)), 0, n[a] - 1);
        }
    };
    g.cellStart.assign(cells + 1, 0);
    for (int pass = 0; pass < 2; ++pass) {
        std::vector<int> fill(g.cellStart.begin(), g.cellStart.end() - 1);
        for (std::size_t i = 0; i < triangles.size(); ++i) {
            glm::ivec3 c0, c1;
            cellRange(triangles[i], c0, c1);
            for (int z = c0.z; z <= c1.z; ++z)
                for (int y = c0.y; y <= c1.y; ++y)
                    for (int x = c0.x; x <= c1.x; ++x) {
                        const std::size_t c =
                            std::size_t(x) +
                            std::size_t(n.x) * (std::size_t(y) + std::size_t(n.y) * std::size_t(z));
                        if (pass == 0)
                            ++g.cellStart[c + 1];
                        else
                            g.cellTriangles[std::size_t(fill[c]++)] = int(i);
                    }
        }
        if (pass == 0) {
            for (std::size_t c = 0; c < cells; ++c)
                g.cellStart[c + 1] += g.cellStart[c];
            g.cellTriangles.assign(std::size_t(g.cellStart[cells]), 0);
        }
    }
    return g;
}

// Task 37.5 (§37.7.2): the cell where the ray enters, then one step at a time across the wall
// it meets first (Amanatides and Woo 1987). A hit may lie beyond the current cell (its triangle
// reaches further): the walk stops only when the next wall is past the closest hit.
std::optional<Hit> traceGrid(const Grid& grid, const Ray& ray, Query query, TraceStats& stats) {
    if (grid.triangles.empty()) return std::nullopt;
    const PreparedRay r = prepareRay(ray);
    float tEnter;
    if (!boxEntry(r, grid.bounds, ray.tMax, tEnter)) return std::nullopt;
    const glm::ivec3 n = grid.resolution;
    glm::ivec3 cell, step;
    glm::vec3 tNext, tDelta;
    const glm::vec3 p = ray.origin + tEnter * ray.direction;
    for (int a = 0; a < 3; ++a) {
        const float size = grid.cellSize[a];
        cell[a] = size > 0
                      ? std::clamp(int(std::floor((p[a] - grid.bounds.lo[a]) / size)), 0, n[a] - 1)
                      : 0;
        const float d = ray.direction[a];
        if (d > 0) {
            step[a] = 1;
            tNext[a] = (grid.bounds.lo[a] + float(cell[a] + 1) * size - ray.origin[a]) / d;
            tDelta[a] = size / d;
        } else if (d < 0) {
            step[a] = -1;
            tNext[a] = (grid.bounds.lo[a] + float(cell[a]) * size - ray.origin[a]) / d;
            tDelta[a] = -size / d;
        } else {
            step[a] = 0;
            tNext[a] = kInfinity;
            tDelta[a] = kInfinity;
        }
    }
    std::optional<Hit> best;
    float tMax = ray.tMax;
    for (;;) {
        ++stats.nodesVisited;
        const std::size_t c =
            std::size_t(cell.x) +
            std::size_t(n.x) * (std::size_t(cell.y) + std::size_t(n.y) * std::size_t(cell.z));
        for (int k = grid.cellStart[c]; k < grid.cellStart[c + 1]; ++k) {
            const int i = grid.cellTriangles[std::size_t(k)];
            Hit h;
            ++stats.trianglesTested;
            if (!intersectTriangle(r, grid.triangles[std::size_t(i)], tMax, h)) continue;
            h.triangle = i;
            best = h;
            if (query == Query::Any) return best;
            tMax = h.t;
        }
        const int a = tNext.x <= tNext.y && tNext.x <= tNext.z ? 0 : (tNext.y <= tNext.z ? 1 : 2);
        if (tNext[a] > tMax) break; // the next cell starts beyond the closest hit (or tMax)
        cell[a] += step[a];
        if (cell[a] < 0 || cell[a] >= n[a]) break;
        tNext[a] += tDelta[a];
    }
    return best;
}

// Task 37.6 (§37.6.3): per node, the centroids binned along each axis; the sweep from both ends
// gives every plane's cost kT + (A_L N_L + A_R N_R) / A kI, the parent's area A making it
// comparable with the leaf's N kI. The cheapest plane splits, unless a leaf costs no more and
// is small enough. Coincident centroids cannot be binned: they split at the middle index.
Bvh buildBvh(const Triangles& triangles, const BuildOptions& options) {
    Bvh bvh;
    const int count = int(triangles.size());
    if (count == 0) return bvh;
    std::vector<int> order(static_cast<std::size_t>(count));
    std::vector<glm::vec3> centroid(static_cast<std::size_t>(count));
    std::vector<Box> box(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i) {
        order[std::size_t(i)] = i;
        centroid[std::size_t(i)] = centroidOf(triangles[std::size_t(i)]);
        box[std::size_t(i)] = boxOf(triangles[std::size_t(i)]);
    }
    const int bins = std::max(options.bins, 2);
    struct BuildItem { // one node's share: triangles [begin, end) of the working order
        int node, begin, end, depth;
    };
    std::vector<Box> binBox(static_cast<std::size_t>(bins)),
        rightBox(static_cast<std::size_t>(bins));
    std::vector<int> binCount(static_cast<std::size_t>(bins));
    bvh.nodes.reserve(std::size_t(2 * count));
    bvh.nodes.emplace_back();
    std::vector<BuildItem> work = {{0, 0, count, 0}};
    while (!work.empty()) {
        const BuildItem item = work.back();
        work.pop_back();
        Box bounds, centres;
        for (int k = item.begin; k < item.end; ++k) {
            bounds.grow(box[std::size_t(order[std::size_t(k)])]);
            centres.grow(centroid[std::size_t(order[std::size_t(k)])]);
        }
        const int n = item.end - item.begin;
        auto makeLeaf = [&] {
            BvhNode& node = bvh.nodes[std::size_t(item.node)];
            node.lo = bounds.lo;
            node.hi = bounds.hi;
            node.offset = item.begin;
            node.count = n;
        };
        if (n == 1 || item.depth >= kMaxBvhDepth - 1) {
            makeLeaf();
            continue;
        }
        // The cheapest plane over the three axes: split after bin `bestBin` of `bestAxis`.
        float bestCost = kInfinity;
        int bestAxis = -1, bestBin = -1;
        const float parentArea = bounds.area();
        for (int axis = 0; axis < 3; ++axis) {
            const float lo = centres.lo[axis], extent = centres.hi[axis] - centres.lo[axis];
            if (!(extent > 0)) continue;
            std::fill(binBox.begin(), binBox.end(), Box{});
            std::fill(binCount.begin(), binCount.end(), 0);
            for (int k = item.begin; k < item.end; ++k) {
                const int i = order[std::size_t(k)];
                const int b = std::min(
                    bins - 1, int(float(bins) * (centroid[std::size_t(i)][axis] - lo) / extent));
                binBox[std::size_t(b)].grow(box[std::size_t(i)]);
                ++binCount[std::size_t(b)];
            }
            Box right;
            for (int b = bins - 1; b > 0; --b) {
                right.grow(binBox[std::size_t(b)]);
                rightBox[std::size_t(b)] = right;
            }
            Box left;
            int nLeft = 0;
            for (int b = 0; b < bins - 1; ++b) {
                left.grow(binBox[std::size_t(b)]);
                nLeft += binCount[std::size_t(b)];
                const int nRight = n - nLeft;
                if (nLeft == 0 || nRight == 0) continue;
                const float cost =
                    kTraversalCost + kIntersectionCost *
                                         (left.area() * float(nLeft) +
                                          rightBox[std::size_t(b) + 1].area() * float(nRight)) /
                                         parentArea;
                if (cost < bestCost) {
                    bestCost = cost;
                    bestAxis = axis;
                    bestBin = b;
                }
            }
        }
        const float leafCost = kIntersectionCost * float(n);
        if (n <= options.maxLeafSize && (bestAxis < 0 || leafCost <= bestCost)) {
            makeLeaf();
            continue;
        }
        int mid = item.begin + n / 2;
        if (bestAxis >= 0) {
            const float lo = centres.lo[bestAxis];
            const float extent = centres.hi[bestAxis] - lo;
            auto inLeft = [&](int i) {
                const int b =
                    std::min(bins - 1,
                             int(float(bins) * (centroid[std::size_t(i)][bestAxis] - lo) / extent));
                return b <= bestBin;
            };
            mid = int(std::stable_partition(order.begin() + item.begin, order.begin() + item.end,
                                            inLeft) -
                      order.begin());
        }
        const int first = int(bvh.nodes.size());
        bvh.nodes.emplace_back();
        bvh.nodes.emplace_back();
        BvhNode& node = bvh.nodes[std::size_t(item.node)];
        node.lo = bounds.lo;
        node.hi = bounds.hi;
        node.offset = first;
        node.count = 0;
        work.push_back({first + 1, mid, item.end, item.depth + 1});
        work.push_back({first, item.begin, mid, item.depth + 1});
    }
    bvh.triangles.reserve(std::size_t(count));
    for (int i : order)
        bvh.triangles.push_back(triangles[std::size_t(i)]);
    bvh.ids = std::move(order);
    return bvh;
}

// Task 37.7 (§37.6.3): a stack of nodes still to visit with the t where the ray enters each;
// of two children the nearer is visited first, and a node is skipped when it starts beyond the
// closest hit found so far.
std::optional<Hit> traceBvh(const Bvh& bvh, const Ray& ray, Query query, TraceStats& stats) {
    if (bvh.nodes.empty()) return std::nullopt;
    const PreparedRay r = prepareRay(ray);
    // The slab test of boxEntry with what it needs per ray hoisted out of the loop: which of lo
    // and hi each axis meets first, and the widening applied once to the nearest far plane.
    constexpr float kWiden = 1.0f + 2.0f * (3.0f * 0x1p-24f) / (1.0f - 3.0f * 0x1p-24f);
    const glm::vec3 o = ray.origin, inv = r.invDirection;
    const bool back[3] = {std::signbit(inv.x), std::signbit(inv.y), std::signbit(inv.z)};
    float tMax = ray.tMax;
    auto enters = [&](const BvhNode& node, float& tEntry) {
        const float* lo = &node.lo.x;
        const float* hi = &node.hi.x;
        float t0 = ray.tMin, far = kInfinity;
        for (int a = 0; a < 3; ++a) {
            const float tNear = ((back[a] ? hi[a] : lo[a]) - o[a]) * inv[a];
            const float tFar = ((back[a] ? lo[a] : hi[a]) - o[a]) * inv[a];
            t0 = tNear > t0 ? tNear : t0; // NaN (0 * infinity): false, t0 stays
            far = tFar < far ? tFar : far;
        }
        far *= kWiden;
        const float t1 = far < tMax ? far : tMax;
        tEntry = t0;
        return t0 <= t1;
    };
    float tEntry;
    if (!enters(bvh.nodes[0], tEntry)) return std::nullopt;
    struct Pending {
        int node;
        float tEntry;
    };
    Pending stack[kMaxBvhDepth];
    int top = 0;
    int index = 0;
    long visited = 0, tested = 0;
    std::optional<Hit> best;
    for (;;) {
        ++visited;
        const BvhNode& node = bvh.nodes[std::size_t(index)];
        if (node.count > 0) {
            for (int k = node.offset; k < node.offset + node.count; ++k) {
                Hit h;
                ++tested;
                if (!intersectTriangle(r, bvh.triangles[std::size_t(k)], tMax, h)) continue;
                h.triangle = bvh.ids[std::size_t(k)];
                best = h;
                if (query == Query::Any) {
                    stats.nodesVisited += visited;
                    stats.trianglesTested += tested;
                    return best;
                }
                tMax = h.t;
            }
        } else {
            float t0, t1;
            const bool hit0 = enters(bvh.nodes[std::size_t(node.offset)], t0);
            const bool hit1 = enters(bvh.nodes[std::size_t(node.offset) + 1], t1);
            if (hit0 && hit1) {
                const bool firstNearer = t0 <= t1;
                stack[top++] = {firstNearer ? node.offset + 1 : node.offset, firstNearer ? t1 : t0};
                index = firstNearer ? node.offset : node.offset + 1;
                continue;
            }
            if (hit0 || hit1) {
                index = hit0 ? node.offset : node.offset + 1;
                continue;
            }
        }
        // Next: the latest node put aside that does not start beyond the closest hit.
        while (top > 0 && stack[top - 1].tEntry > tMax)
            --top;
        if (top == 0) break;
        index = stack[--top].node;
    }
    stats.nodesVisited += visited;
    stats.trianglesTested += tested;
    return best;
}

// Task 37.8 (§37.6.2): the node's box cut in half across its longest side; a triangle goes to
// each side its box reaches (both, when it straddles the plane). Stops at maxLeafSize, at the
// depth 8 + 1.3 log2 n (pbrt's rule), or when more than half the triangles would go to both
// sides (the plane separates too little to pay for the copies).
KdTree buildKdTree(const Triangles& triangles, int maxLeafSize) {
    KdTree tree;
    tree.triangles = triangles;
    for (const Triangle& t : triangles)
        tree.bounds.grow(boxOf(t));
    const int maxDepth =
        std::min(kMaxKdStack - 1,
                 int(8 + 1.3 * std::log2(double(std::max<std::size_t>(triangles.size(), 1)))));
    struct Item {
        int node;
        Box box;
        std::vector<int> ids;
        int depth;
    };
    std::vector<int> all(triangles.size());
    for (std::size_t i = 0; i < all.size(); ++i)
        all[i] = int(i);
    tree.nodes.emplace_back();
    std::vector<Item> work;
    work.push_back({0, tree.bounds, std::move(all), 0});
    while (!work.empty()) {
        Item item = std::move(work.back());
        work.pop_back();
        auto makeLeaf = [&] {
            KdNode& node = tree.nodes[std::size_t(item.node)];
            node.axis = 3;
            node.offset = int(tree.leafTriangles.size());
            node.count = int(item.ids.size());
            tree.leafTriangles.insert(tree.leafTriangles.end(), item.ids.begin(), item.ids.end());
        };
        const int n = int(item.ids.size());
        const int axis = item.box.longestAxis();
        const float split = item.box.centre()[axis];
        if (n <= maxLeafSize || item.depth >= maxDepth || !(item.box.extent()[axis] > 0)) {
            makeLeaf();
            continue;
        }
        std::vector<int> below, above;
        for (int i : item.ids) {
            const Box b = boxOf(triangles[std::size_t(i)]);
            if (b.lo[axis] <= split) below.push_back(i);
            if (b.hi[axis] >= split) above.push_back(i);
        }
        if (below.size() + above.size() > std::size_t(n) * 3 / 2) {
            makeLeaf();
            continue;
        }
        const int first = int(tree.nodes.size());
        tree.nodes.emplace_back(); // below: first
        tree.nodes.emplace_back(); // above: first + 1
        KdNode& node = tree.nodes[std::size_t(item.node)];
        node.axis = axis;
        node.split = split;
        node.offset = first;
        Box boxBelow = item.box, boxAbove = item.box;
        boxBelow.hi[axis] = split;
        boxAbove.lo[axis] = split;
        work.push_back({first + 1, boxAbove, std::move(above), item.depth + 1});
        work.push_back({first, boxBelow, std::move(below), item.depth + 1});
    }
    return tree;
}

// Task 37.8 (§37.6.1): the interval [t0, t1] of the ray in the node; the plane's t cuts it into
// the near child's part and the far child's; the far part waits on a stack. A leaf's hit beyond
// its own interval may be beaten in a later leaf: the walk ends only when the next interval
// starts beyond the closest hit.
std::optional<Hit> traceKdTree(const KdTree& tree, const Ray& ray, Query query, TraceStats& stats) {
    if (tree.triangles.empty()) return std::nullopt;
    const PreparedRay r = prepareRay(ray);
    float t0, tMax = ray.tMax;
    if (!boxEntry(r, tree.bounds, tMax, t0)) return std::nullopt;
    float t1 = tMax;
    // The exit point: the far ends of the three slabs (the box is entered, so this is finite
    // unless tMax is infinite and the ray starts inside; either bound is safe).
    for (int a = 0; a < 3; ++a) {
        const float tLo = (tree.bounds.lo[a] - ray.origin[a]) * r.invDirection[a];
        const float tHi = (tree.bounds.hi[a] - ray.origin[a]) * r.invDirection[a];
        const float tFar = std::max(tLo, tHi) * 1.0000005f;
        t1 = tFar < t1 ? tFar : t1;
    }
    struct Pending {
        int node;
        float t0, t1;
    };
    Pending stack[kMaxKdStack];
    int top = 0;
    int index = 0;
    std::optional<Hit> best;
    for (;;) {
        if (t0 > tMax) { // this node starts beyond the closest hit
            if (top == 0) break;
            --top;
            index = stack[top].node;
            t0 = stack[top].t0;
            t1 = stack[top].t1;
            continue;
        }
        ++stats.nodesVisited;
        const KdNode& node = tree.nodes[std::size_t(index)];
        if (node.axis < 3) {
            const int a = node.axis;
            const float o = ray.origin[a];
            const float tSplit = (node.split - o) * r.invDirection[a];
            const bool belowFirst = o < node.split || (o == node.split && ray.direction[a] <= 0);
            const int nearChild = belowFirst ? node.offset : node.offset + 1;
            const int farChild = belowFirst ? node.offset + 1 : node.offset;
            if (tSplit > t1 || tSplit <= 0) {
                index = nearChild;
            } else if (tSplit < t0) {
                index = farChild;
            } else { // NaN (the ray in the plane) comes here too: both sides
                stack[top++] = {farChild, tSplit == tSplit ? tSplit : t0, t1};
                index = nearChild;
                if (tSplit == tSplit) t1 = tSplit;
            }
            continue;
        }
        for (int k = node.offset; k < node.offset + node.count; ++k) {
            const int i = tree.leafTriangles[std::size_t(k)];
            Hit h;
            ++stats.trianglesTested;
            if (!intersectTriangle(r, tree.triangles[std::size_t(i)], tMax, h)) continue;
            h.triangle = i;
            best = h;
            if (query == Query::Any) return best;
            tMax = h.t;
        }
        if (top == 0) break;
        --top;
        index = stack[top].node;
        t0 = stack[top].t0;
        t1 = stack[top].t1;
    }
    return best;
}

} // namespace accel
