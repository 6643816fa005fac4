// Ray queries over a scene's triangles through Embree 3 (common/README.md): the nearest hit along a
// ray, and whether anything is hit at all (a shadow ray). The labs after chapter 15 trace real
// scenes with it; lab 37 builds its own acceleration structures and races them against it.
// Library cg_raytrace (links Embree): a lab asks for it with cg_add_lab(... LIBS cg_raytrace).
#pragma once
#include "cg/scene.h"

#include <glm/vec3.hpp>
#include <limits>
#include <memory>
#include <optional>

namespace cg {

struct RayHit {
    double t;              // origin + t * direction is the hit point
    int triangle;          // index into Scene::triangles
    double b1, b2;         // barycentric weights of p[1] and p[2]; p[0]'s is 1 - b1 - b2
    glm::dvec3 faceNormal; // unit normalize((p1 - p0) x (p2 - p0)): the front side, in double
};

class RayScene {
public:
    // Builds a bounding volume hierarchy over scene.triangles (the scene must outlive this).
    // Embree intersects in single precision, watertight (its robust mode): a ray through an
    // edge shared by two triangles hits one of them. Throws cg::InputError if Embree fails.
    explicit RayScene(const Scene& scene);
    ~RayScene();
    RayScene(const RayScene&) = delete;
    RayScene& operator=(const RayScene&) = delete;

    // The nearest triangle with tMin < t < tMax, if any. Both sides of a triangle are hit.
    // Safe to call from many threads at once.
    std::optional<RayHit> closestHit(const glm::dvec3& origin, const glm::dvec3& direction,
                                     double tMin = 0.0,
                                     double tMax = std::numeric_limits<double>::infinity()) const;
    // Whether any triangle is hit with tMin < t < tMax; faster than closestHit.
    bool anyHit(const glm::dvec3& origin, const glm::dvec3& direction, double tMin = 0.0,
                double tMax = std::numeric_limits<double>::infinity()) const;

    const Scene& scene() const { return scene_; }

private:
    struct Impl;
    const Scene& scene_;
    std::unique_ptr<Impl> impl_;
};

} // namespace cg
