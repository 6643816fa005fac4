// Lab 37-bvh: what the tests share: Embree 3 as the reference no one here wrote (its robust,
// watertight mode, single precision like the lab), the brute force every structure must agree
// with, the SAH cost of a built tree and the exhaustive optimum for small inputs, and scenes.
#pragma once
#include "accel.h"
#include "cg/testing.h"
#include "query.h"
#include "scenes.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <embree3/rtcore.h>
#include <functional>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace bvhtest {

using namespace accel;

// A ray from o along d, hits counted for tMin < t < tMax.
inline Ray rayFrom(glm::vec3 o, glm::vec3 d, float tMin = 0, float tMax = kInfinity) {
    Ray r;
    r.origin = o;
    r.direction = d;
    r.tMin = tMin;
    r.tMax = tMax;
    return r;
}

// ---- Embree ------------------------------------------------------------------------------------

class Embree {
public:
    explicit Embree(const Triangles& triangles) {
        device_ = rtcNewDevice("threads=1");
        scene_ = rtcNewScene(device_);
        rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
        if (!triangles.empty()) {
            RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
            const std::size_t n = triangles.size();
            auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
                g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * n));
            auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
                g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), n));
            for (std::size_t i = 0; i < n; ++i) {
                const glm::vec3 p[3] = {triangles[i].p0, triangles[i].p1, triangles[i].p2};
                for (int k = 0; k < 3; ++k) {
                    for (int c = 0; c < 3; ++c)
                        v[9 * i + 3 * std::size_t(k) + std::size_t(c)] = p[k][c];
                    idx[3 * i + std::size_t(k)] = unsigned(3 * i + std::size_t(k));
                }
            }
            rtcCommitGeometry(g);
            rtcAttachGeometry(scene_, g);
            rtcReleaseGeometry(g);
        }
        rtcCommitScene(scene_);
    }
    ~Embree() {
        rtcReleaseScene(scene_);
        rtcReleaseDevice(device_);
    }
    Embree(const Embree&) = delete;
    Embree& operator=(const Embree&) = delete;

    std::optional<Hit> closest(const Ray& r) const {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        RTCRayHit rh;
        fill(rh.ray, r);
        rh.hit.geomID = rh.hit.primID = rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(scene_, &context, &rh);
        if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
        return Hit{rh.ray.tfar, int(rh.hit.primID), rh.hit.u, rh.hit.v};
    }
    bool any(const Ray& r) const {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        RTCRay ray;
        fill(ray, r);
        rtcOccluded1(scene_, &context, &ray);
        return ray.tfar < 0.0f;
    }

private:
    static void fill(RTCRay& ray, const Ray& r) {
        ray.org_x = r.origin.x;
        ray.org_y = r.origin.y;
        ray.org_z = r.origin.z;
        ray.dir_x = r.direction.x;
        ray.dir_y = r.direction.y;
        ray.dir_z = r.direction.z;
        ray.tnear = r.tMin;
        ray.tfar = r.tMax;
        ray.time = 0;
        ray.mask = 0xffffffffu;
        ray.id = 0;
        ray.flags = 0;
    }
    RTCDevice device_ = nullptr;
    RTCScene scene_ = nullptr;
};

// ---- brute force -------------------------------------------------------------------------------

// Every triangle through your intersectTriangle (Task 37.1), the closest kept: what each
// structure must reproduce, triangle for triangle.
inline std::optional<Hit> bruteForce(const Triangles& triangles, const Ray& ray) {
    // All the hits in (tMin, tMax), then the one of least t (the first listed of equal ones).
    const PreparedRay r = prepareRay(ray);
    std::vector<Hit> hits;
    int index = 0;
    for (const Triangle& triangle : triangles) {
        Hit h;
        if (intersectTriangle(r, triangle, ray.tMax, h)) {
            h.triangle = index;
            hits.push_back(h);
        }
        ++index;
    }
    if (hits.empty()) return std::nullopt;
    return *std::min_element(hits.begin(), hits.end(),
                             [](const Hit& a, const Hit& b) { return a.t < b.t; });
}

inline std::string describe(const Ray& r) {
    std::ostringstream s;
    s.precision(9);
    s << "ray from (" << r.origin.x << ", " << r.origin.y << ", " << r.origin.z << ") along ("
      << r.direction.x << ", " << r.direction.y << ", " << r.direction.z << "), t in (" << r.tMin
      << ", " << r.tMax << ")";
    return s.str();
}

// Whether a structure's closest hit is the brute force's: both miss, or both hit at the same t
// (to 1e-6 of t: two triangles through one edge may tie) with a triangle that your own test hits
// at exactly the t and weights reported.
inline std::string closestProblem(const Triangles& triangles, const Ray& ray,
                                  const std::optional<Hit>& got) {
    const std::optional<Hit> want = bruteForce(triangles, ray);
    if (!want && !got) return "";
    if (want && !got)
        return describe(ray) + ": misses, but triangle " + std::to_string(want->triangle) +
               " is hit at t = " + std::to_string(want->t);
    if (!want && got)
        return describe(ray) + ": hits triangle " + std::to_string(got->triangle) +
               " at t = " + std::to_string(got->t) + ", but the brute force finds nothing";
    if (got->triangle < 0 || got->triangle >= int(triangles.size()))
        return describe(ray) + ": hit names triangle " + std::to_string(got->triangle) + " of " +
               std::to_string(triangles.size());
    Hit own;
    const bool hits =
        intersectTriangle(prepareRay(ray), triangles[std::size_t(got->triangle)], ray.tMax, own);
    if (!hits || own.t != got->t || own.b1 != got->b1 || own.b2 != got->b2)
        return describe(ray) + ": reports triangle " + std::to_string(got->triangle) +
               " at t = " + std::to_string(got->t) +
               ", which intersectTriangle does not give for that triangle";
    if (std::abs(got->t - want->t) > 1e-6f * want->t)
        return describe(ray) + ": closest hit at t = " + std::to_string(got->t) + " (triangle " +
               std::to_string(got->triangle) + "), but triangle " + std::to_string(want->triangle) +
               " is hit nearer, at t = " + std::to_string(want->t);
    return "";
}

// A structure's two queries against the brute force on every ray: the first few problems.
struct Agreement {
    int closestWrong = 0, anyWrong = 0;
    std::string first;
};
inline Agreement agreeWithBruteForce(const RayQuery& q, const Triangles& triangles,
                                     const std::vector<Ray>& rays) {
    Agreement a;
    for (const Ray& r : rays) {
        TraceStats s;
        const std::string p = closestProblem(triangles, r, q.closestHit(r, s));
        if (!p.empty()) {
            ++a.closestWrong;
            if (a.first.empty()) a.first = "closest hit: " + p;
        }
        const bool any = q.anyHit(r, s);
        if (any != bruteForce(triangles, r).has_value()) {
            ++a.anyWrong;
            if (a.first.empty())
                a.first =
                    "any hit: " + describe(r) +
                    (any ? ": says yes, but nothing is hit" : ": says no, but a triangle is hit");
        }
    }
    return a;
}

// ---- SAH ---------------------------------------------------------------------------------------

// The SAH cost of a built BVH (§37.6.3), its areas relative to the root's: the sum over inner
// nodes of kTraversalCost A(n) / A(root) and over leaves of kIntersectionCost N A(n) / A(root).
inline double sahCost(const Bvh& bvh) {
    const double root = Box{bvh.nodes[0].lo, bvh.nodes[0].hi}.area();
    double cost = 0;
    for (const BvhNode& n : bvh.nodes) {
        const double a = Box{n.lo, n.hi}.area() / root;
        cost += a * (n.count > 0 ? double(kIntersectionCost) * n.count : double(kTraversalCost));
    }
    return cost;
}

// The least SAH cost of any binary hierarchy over the triangles (leaves of any size), by
// dynamic programming over the subsets: cost(S) = min(kI |S|, kT + min over splits S = L + R of
// (A(L) cost(L) + A(R) cost(R)) / A(S)), then divided out to the root's area as sahCost does.
// 3^n work: n <= 10.
inline double optimalSahCost(const Triangles& t) {
    const int n = int(t.size());
    const unsigned full = (1u << n) - 1;
    std::vector<double> area(full + 1), cost(full + 1);
    for (unsigned s = 1; s <= full; ++s) {
        Box b;
        for (int i = 0; i < n; ++i)
            if (s & (1u << i)) b.grow(boxOf(t[std::size_t(i)]));
        area[s] = b.area();
    }
    for (unsigned s = 1; s <= full; ++s) {
        double best = double(kIntersectionCost) * __builtin_popcount(s);
        // Splits L + R with L holding the lowest member of S, so each pair is seen once.
        const unsigned low = s & (~s + 1);
        for (unsigned l = (s - 1) & s; l > 0; l = (l - 1) & s) {
            if (!(l & low)) continue;
            const unsigned r = s ^ l;
            const double c =
                double(kTraversalCost) + (area[l] * cost[l] + area[r] * cost[r]) / area[s];
            best = std::min(best, c);
        }
        cost[s] = best;
    }
    return cost[full];
}

// ---- scenes ------------------------------------------------------------------------------------

inline Box boundsOf(const Triangles& t) {
    Box b;
    for (const Triangle& x : t)
        b.grow(boxOf(x));
    return b;
}

// Rays from a box twice the scene's size towards points of the scene's box.
inline std::vector<Ray> raysAt(const Triangles& t, int n, std::uint64_t seed) {
    const Box b = boundsOf(t);
    Box around = b;
    around.lo -= 0.5f * b.extent() + glm::vec3(0.01f);
    around.hi += 0.5f * b.extent() + glm::vec3(0.01f);
    return randomRays(n, around, b, seed);
}

// A flat grid of n x n unit squares in the plane z = 0, two triangles each, corners on whole
// numbers: rays straight down through its corners and edges lie along cell faces and box faces.
inline Triangles flatGrid(int n) {
    Triangles t;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const glm::vec3 a(i, j, 0), b(i + 1, j, 0), c(i + 1, j + 1, 0), d(i, j + 1, 0);
            t.push_back({a, b, c});
            t.push_back({a, c, d});
        }
    return t;
}

// Squares of side 2 centred on the z axis at z = 1, 2, ..., n (two triangles each), listed in a
// scrambled order so the nearest is not the first.
inline Triangles stack(int n) {
    Triangles t;
    for (int k = 0; k < n; ++k) {
        const float z = float((k * 37) % n + 1);
        t.push_back({{-1, -1, z}, {1, -1, z}, {1, 1, z}});
        t.push_back({{-1, -1, z}, {1, 1, z}, {-1, 1, z}});
    }
    return t;
}

inline TraceStats traced(const RayQuery& q, const Ray& r) {
    TraceStats s;
    q.closestHit(r, s);
    return s;
}

} // namespace bvhtest
