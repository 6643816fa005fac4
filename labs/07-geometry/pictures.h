// Lab 07-geometry: the pictures, drawn through your functions (given: read it, don't edit it).
// The driver writes them and the Images tests compare them with the references, so both draw
// exactly these. A picture covers the square [0, 1]^2, y up; each pixel shows what your function
// says about the point at its centre (no antialiasing: every pixel is one exact question).
#pragma once
#include "cg/image.h"
#include "geometry.h"
#include <algorithm>
#include <cmath>

namespace geometry {

// The pentagram {5/2} (§7.10.2): five points evenly spaced on a circle, the first straight up,
// joined to every second one. It turns counter-clockwise twice around its centre.
inline Polygon pentagram(glm::dvec2 centre = {0.5, 0.5}, double radius = 0.45) {
    Polygon star;
    for (int k = 0; k < 5; ++k) {
        const double angle = M_PI / 2 + k * (4 * M_PI / 5); // 144 degrees a step
        star.push_back(centre + radius * glm::dvec2(std::cos(angle), std::sin(angle)));
    }
    return star;
}

// The triangle of the barycentric picture, counter-clockwise.
struct PictureTriangle {
    glm::dvec2 a{0.08, 0.12}, b{0.94, 0.30}, c{0.36, 0.92};
};

// The point of [0, 1]^2 at the centre of pixel (x, y) of a size x size picture (row 0 on top).
inline glm::dvec2 pixelCentre(int x, int y, int size) {
    return {(x + 0.5) / size, 1.0 - (y + 0.5) / size};
}

// Inside (dark blue) or outside (white) under the rule, for every pixel centre.
inline cg::Image insideMap(const Polygon& polygon, FillRule rule, int size) {
    cg::Image image(size, size, 3, 1.0f);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            if (insidePolygon(pixelCentre(x, y, size), polygon, rule))
                image.setRgb(x, y, {0.02f, 0.08f, 0.35f});
    return image;
}

// The winding number at every pixel centre: 0 white, 1 light blue, 2 dark blue, 3 or more
// black; negative numbers in shades of red (-1 light, -2 and below dark).
inline cg::Image windingMap(const Polygon& polygon, int size) {
    const glm::vec3 positive[] = {
        {1, 1, 1}, {0.35f, 0.55f, 0.9f}, {0.02f, 0.08f, 0.35f}, {0, 0, 0}};
    const glm::vec3 negative[] = {{0.95f, 0.4f, 0.3f}, {0.45f, 0.02f, 0.02f}};
    cg::Image image(size, size, 3);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const int w = windingNumber(pixelCentre(x, y, size), polygon);
            image.setRgb(x, y, w >= 0 ? positive[std::min(w, 3)] : negative[std::min(-w, 2) - 1]);
        }
    return image;
}

// Every pixel centre inside the triangle coloured (alpha, beta, gamma) as red, green, blue, so
// each vertex gets a pure primary and the centroid a grey; white where a coordinate is negative
// (outside) or the triangle is degenerate.
inline cg::Image barycentricPicture(const PictureTriangle& tri, int size) {
    cg::Image image(size, size, 3, 1.0f);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const auto abg = barycentric(pixelCentre(x, y, size), tri.a, tri.b, tri.c);
            if (!abg || abg->x < 0 || abg->y < 0 || abg->z < 0) continue;
            image.setRgb(x, y, glm::clamp(glm::vec3(*abg), 0.0f, 1.0f));
        }
    return image;
}

} // namespace geometry
