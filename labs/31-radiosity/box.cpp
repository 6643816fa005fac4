// Lab 31-radiosity: the box's patches (given).
#include "box.h"
#include "cg/error.h"
#include <cmath>
#include <string>

namespace lab31 {

const char* wallName(Wall wall) {
    switch (wall) {
    case Wall::Lamp: return "lamp";
    case Wall::Floor: return "floor";
    case Wall::Ceiling: return "ceiling";
    case Wall::Back: return "back";
    case Wall::Left: return "left";
    case Wall::Right: return "right";
    case Wall::Front: return "front";
    }
    return "?";
}

namespace {

// a x b patches covering the rectangle corner + s u + t v.
void subdivide(Box& box, Wall wall, glm::dvec3 corner, glm::dvec3 u, glm::dvec3 v, int a, int b,
               glm::dvec3 rho) {
    for (int i = 0; i < a; ++i)
        for (int j = 0; j < b; ++j) {
            Patch p;
            p.corner = corner + (double(i) / a) * u + (double(j) / b) * v;
            p.edgeU = u / double(a);
            p.edgeV = v / double(b);
            p.reflectance = rho;
            box.patches.push_back(p);
            box.walls.push_back(wall);
        }
}

} // namespace

Box cornellBox(const BoxOptions& o) {
    if (o.subdivisions < 1 || o.subdivisions > 64)
        throw cg::InputError("subdivisions: from 1 to 64 patches along a wall, not " +
                             std::to_string(o.subdivisions));
    if (!(o.grey < 1.0))
        throw cg::InputError("grey reflectance: below 1 (a box that reflects everything has no "
                             "finite radiosity), not " + std::to_string(o.grey));
    const glm::dvec3 white = o.grey >= 0 ? glm::dvec3(o.grey) : glm::dvec3(0.73);
    const glm::dvec3 red = o.grey >= 0 ? glm::dvec3(o.grey) : glm::dvec3(0.63, 0.06, 0.05);
    const glm::dvec3 green = o.grey >= 0 ? glm::dvec3(o.grey) : glm::dvec3(0.12, 0.45, 0.09);
    const int n = o.subdivisions, m = (n + 1) / 2;
    Box box;
    // The lamp: x, z in [-0.25, 0.25] at y = 2, facing down (-y).
    Patch lamp;
    lamp.corner = {-0.25, 2.0, -0.25};
    lamp.edgeU = {0.5, 0.0, 0.0};
    lamp.edgeV = {0.0, 0.0, 0.5};
    lamp.emission = M_PI * glm::dvec3(kLampRadiance[0], kLampRadiance[1], kLampRadiance[2]);
    box.patches.push_back(lamp);
    box.walls.push_back(Wall::Lamp);
    // Every wall faces into the box: edgeU x edgeV points inwards.
    subdivide(box, Wall::Floor, {-1, 0, 1}, {2, 0, 0}, {0, 0, -2}, n, n, white);
    const double cuts[4] = {-1.0, -0.25, 0.25, 1.0};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            if (i == 1 && j == 1) continue; // the lamp
            subdivide(box, Wall::Ceiling, {cuts[i], 2, cuts[j]}, {cuts[i + 1] - cuts[i], 0, 0},
                      {0, 0, cuts[j + 1] - cuts[j]}, m, m, white);
        }
    subdivide(box, Wall::Back, {-1, 0, -1}, {2, 0, 0}, {0, 2, 0}, n, n, white);
    subdivide(box, Wall::Left, {-1, 0, -1}, {0, 2, 0}, {0, 0, 2}, n, n, red);
    subdivide(box, Wall::Right, {1, 0, -1}, {0, 0, 2}, {0, 2, 0}, n, n, green);
    if (o.closed) subdivide(box, Wall::Front, {-1, 0, 1}, {0, 2, 0}, {2, 0, 0}, n, n, white);
    return box;
}

int patchAt(const Box& box, Wall wall, const glm::dvec3& point) {
    for (size_t i = 0; i < box.patches.size(); ++i) {
        if (box.walls[i] != wall) continue;
        const Patch& p = box.patches[i];
        const glm::dvec3 d = point - p.corner;
        const double s = glm::dot(d, p.edgeU) / glm::dot(p.edgeU, p.edgeU);
        const double t = glm::dot(d, p.edgeV) / glm::dot(p.edgeV, p.edgeV);
        if (s >= 0 && s <= 1 && t >= 0 && t <= 1) return int(i);
    }
    return -1;
}

} // namespace lab31
