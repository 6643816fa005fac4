// Lab 21-manipulators: the given helpers of manipulators.h (not tasks): similarities applied
// and composed, and a camera's pictures of points (cg/camera.h's conventions: OpenGL's).
#include "manipulators.h"

#include <cmath>
#include <glm/geometric.hpp>

namespace manip {

Vec2 apply(const Similarity2& s, const Vec2& p) {
    const double c = std::cos(s.angle), sn = std::sin(s.angle);
    return s.scale * Vec2(c * p.x - sn * p.y, sn * p.x + c * p.y) + s.translation;
}

// a(b(p)) = sa Ra (sb Rb p + tb) + ta: the scales multiply, the angles add.
Similarity2 compose(const Similarity2& a, const Similarity2& b) {
    Similarity2 r;
    r.scale = a.scale * b.scale;
    r.angle = std::remainder(a.angle + b.angle, 2 * M_PI);
    r.translation = apply(a, b.translation);
    return r;
}

void cameraFrame(const cg::Camera& camera, Vec3& right, Vec3& up, Vec3& forward) {
    forward = glm::normalize(camera.target - camera.position);
    right = glm::normalize(glm::cross(forward, camera.up));
    up = glm::cross(right, forward);
}

// The pinhole of cg::Camera: a point at depth d and height h above the view axis is
// h / (d viewWindowHeight) of the window's height above its centre.
Vec2 project(const View& view, const Vec3& world, double* depth) {
    Vec3 right, up, forward;
    cameraFrame(view.camera, right, up, forward);
    const Vec3 v = world - view.camera.position;
    const double d = glm::dot(v, forward);
    if (depth) *depth = d;
    const double h = view.camera.viewWindowHeight() * d; // the window's height at that depth
    return {view.width / 2.0 + glm::dot(v, right) / h * view.height,
            view.height / 2.0 - glm::dot(v, up) / h * view.height};
}

Vec3 unproject(const View& view, const Vec2& pixel, double depth) {
    Vec3 right, up, forward;
    cameraFrame(view.camera, right, up, forward);
    const double perPixel = view.camera.viewWindowHeight() * depth / view.height;
    return view.camera.position + depth * forward +
           perPixel * ((pixel.x - view.width / 2.0) * right - (pixel.y - view.height / 2.0) * up);
}

} // namespace manip
