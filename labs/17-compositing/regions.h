// Lab 17-compositing: the shapes that layers are made of (given: read it, don't edit it).
//
// The lab models nothing but RGBA images (§1.4: model only what the question needs), and
// makes every one of them from a few plane regions painted into a layer (Task 17.2). A region
// is a test, inside(p), of a point p in pixel units: x to the right, y down, pixel (x, y) the
// unit square [x, x + 1) x [y, y + 1), so its centre is (x + 1/2, y + 1/2).
#pragma once
#include <functional>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace comp {

using Region = std::function<bool(glm::dvec2 p)>;

inline Region disc(glm::dvec2 centre, double radius) {
    return [=](glm::dvec2 p) { return glm::distance(p, centre) < radius; };
}

// The points at distance [inner, outer) from the centre.
inline Region ring(glm::dvec2 centre, double inner, double outer) {
    return [=](glm::dvec2 p) {
        const double d = glm::distance(p, centre);
        return d >= inner && d < outer;
    };
}

// The axis-aligned rectangle [min.x, max.x) x [min.y, max.y).
inline Region box(glm::dvec2 min, glm::dvec2 max) {
    return [=](glm::dvec2 p) { return p.x >= min.x && p.x < max.x && p.y >= min.y && p.y < max.y; };
}

// The side of the line through `point` that `normal` points away from: (p - point) . normal < 0.
inline Region halfPlane(glm::dvec2 point, glm::dvec2 normal) {
    return [=](glm::dvec2 p) { return glm::dot(p - point, normal) < 0; };
}

// Everything but the region: a and outside(a) share their edge and no point.
inline Region outside(Region a) {
    return [=](glm::dvec2 p) { return !a(p); };
}

inline Region both(Region a, Region b) {
    return [=](glm::dvec2 p) { return a(p) && b(p); };
}

inline Region either(Region a, Region b) {
    return [=](glm::dvec2 p) { return a(p) || b(p); };
}

} // namespace comp
