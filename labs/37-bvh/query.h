// Lab 37-bvh (given): the one ray-query interface of §37.2 over the four structures, so the
// driver, the tests and the benchmark ask each the same two questions of §37.2.1 the same way.
#pragma once
#include "accel.h"

#include <memory>
#include <optional>
#include <string>

namespace accel {

enum class Structure { List, Grid, Bvh, KdTree };
inline constexpr Structure kStructures[] = {Structure::List, Structure::Grid, Structure::Bvh,
                                            Structure::KdTree};
std::string structureName(Structure s); // "list", "grid", "bvh", "kd-tree"

class RayQuery {
public:
    virtual ~RayQuery() = default;
    // The nearest hit with ray.tMin < t < ray.tMax (§37.2.1's first method).
    virtual std::optional<Hit> closestHit(const Ray& ray, TraceStats& stats) const = 0;
    // Whether anything is hit with ray.tMin < t < ray.tMax (a shadow ray; §37.2.1).
    virtual bool anyHit(const Ray& ray, TraceStats& stats) const = 0;
    // Nodes (or cells) and triangle references the structure holds, for the printed summary.
    virtual std::size_t nodes() const = 0;
    virtual std::size_t references() const = 0;
};

// Builds structure `s` over the triangles (copied): a list, a grid of kGridDensity cells per
// triangle, a BVH with `options`, or a kd-tree with options.maxLeafSize.
std::unique_ptr<RayQuery> makeQuery(Structure s, const Triangles& triangles,
                                    const BuildOptions& options = {});

} // namespace accel
