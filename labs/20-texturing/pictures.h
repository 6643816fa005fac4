// Lab 20-texturing (given): the scenes the driver draws and the image tests compare, each looked
// up through your functions. Grey pictures, linear values in [0, 1] (saved as sRGB PNG), panels
// 2 white pixels apart, small on purpose. The ray casting here is the least each picture needs
// (one plane, one sphere): what is taught is the lookup, not the intersection.
#pragma once
#include "texture.h"
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

namespace texturing {

constexpr int kPlaneWidth = 128, kPlaneHeight = 64; // each panel of plane.png, pixels
constexpr int kBoardTexels = 64, kBoardSquares = 8; // the checkerboard texture
constexpr int kPlateTexels = 512, kPlateSize = 128; // the zone-plate texture; its picture
constexpr int kSphereSize = 64;                     // each panel of surfaces.png

// The ways the pictures look a texture up.
enum class Filter { Nearest, Bilinear, Trilinear };
inline const char* filterName(Filter f) {
    return f == Filter::Nearest ? "nearest" : f == Filter::Bilinear ? "bilinear" : "trilinear";
}

// One lookup by the chosen filter: nearest and bilinear read level 0 only (no MIP map).
inline double lookUp(const Pyramid& pyramid, Filter filter, glm::vec2 uv, const Derivatives& d,
                     Border border) {
    switch (filter) {
    case Filter::Nearest:
        return nearest(pyramid[0], uv, border);
    case Filter::Bilinear:
        return bilinear(pyramid[0], uv, border);
    case Filter::Trilinear:
        break;
    }
    return trilinear(pyramid, uv, d, border);
}

// The checkerboard texture (made directly): 8 x 8 squares of 8 x 8 texels, 0.9 and 0.1.
inline cg::Grid checkerboard() {
    cg::Grid g(kBoardTexels, kBoardTexels);
    const int side = kBoardTexels / kBoardSquares;
    for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < g.width; ++x)
            g.at(x, y) = (x / side + y / side) % 2 ? 0.1 : 0.9;
    return g;
}

// The ground plane y = 0 seen from the eye at (0, 1, 0) looking down -z, the film shifted down
// so that the horizon is near the top: the ray through the point (px, py) of a w x h picture
// (pixels, y down) and the texture coordinates where it meets the plane, one repeat of the
// texture every 4 units; none above the horizon.
inline std::optional<glm::dvec2> planeHit(double px, double py, int w, int h) {
    const double sx = (2 * px / w - 1) * (double(w) / h) * 0.5;
    const double sy = (1 - 2 * py / h) * 0.5 - 0.35; // the ray's direction is (sx, sy, -1)
    if (sy >= -1e-9) return std::nullopt;
    const double t = 1.0 / -sy; // 1 + t sy = 0
    return glm::dvec2(sx * t, -t) / 4.0;
}

// The plane in a w x h picture through one filter: the texture coordinates at each pixel's
// centre, their pixel-to-pixel derivatives from the neighbours' rays (a neighbour above the
// horizon counts as a footprint of the whole texture), times `footprint` (1 is right; more
// blurs, as a level too coarse does). The sky is 0.6.
inline cg::Grid planePicture(const Pyramid& texture, Filter filter, int w, int h,
                             double footprint = 1.0) {
    cg::Grid g(w, h, 0.6);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const auto c = planeHit(x + 0.5, y + 0.5, w, h);
            if (!c) continue;
            const auto right = planeHit(x + 1.5, y + 0.5, w, h);
            const auto down = planeHit(x + 0.5, y + 1.5, w, h);
            const glm::dvec2 ddx = right ? *right - *c : glm::dvec2(1, 1);
            const glm::dvec2 ddy = down ? *down - *c : glm::dvec2(1, 1);
            const Derivatives d{float(ddx.x * footprint), float(ddx.y * footprint),
                                float(ddy.x * footprint), float(ddy.y * footprint)};
            g.at(x, y) = lookUp(texture, filter, glm::vec2(*c), d, Border::Wrap);
        }
    return g;
}

// plane.png: the checkerboard plane by nearest, bilinear (both without MIP maps: aliasing
// toward the horizon), trilinear, and trilinear with the footprint 4 times too large (blur)
// (Tasks 20.1-20.4).
inline cg::Grid planePanels() {
    const Pyramid board = mipPyramid(checkerboard());
    return cg::sideBySide({planePicture(board, Filter::Nearest, kPlaneWidth, kPlaneHeight),
                  planePicture(board, Filter::Bilinear, kPlaneWidth, kPlaneHeight),
                  planePicture(board, Filter::Trilinear, kPlaneWidth, kPlaneHeight),
                  planePicture(board, Filter::Trilinear, kPlaneWidth, kPlaneHeight, 4.0)});
}

// The zone-plate texture: cg::ZonePlate at 512 texels, a quarter cycle a texel at the edges
// (below Nyquist everywhere, so the texture itself holds no alias).
inline cg::Grid zonePlateTexture() {
    const cg::ZonePlate plate{kPlateTexels, 0.25};
    cg::Grid g(kPlateTexels, kPlateTexels);
    for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < g.width; ++x)
            g.at(x, y) = plate(x + 0.5, y + 0.5);
    return g;
}

// The zone-plate texture shrunk 4 times, seen head on: pixel (x, y) of 128 x 128 looks up the
// point a third of a pixel right of and below its centre, derivatives 1/128 (times
// `footprint`). (At the centre itself levels 0 to 2 would agree: bilinear there averages the
// same 4 x 4 block of texels on each, and the level blend would not show.) It is then the 128-pixel
// zone plate cg::ZonePlate{128, 1.0}, 1 cycle a pixel at the edges, so cg::measureAliasing
// measures what each filter let through above Nyquist.
inline cg::Grid shrunkPlate(const Pyramid& plate, Filter filter, double footprint = 1.0) {
    cg::Grid g(kPlateSize, kPlateSize);
    const float step = float(footprint / kPlateSize);
    for (int y = 0; y < kPlateSize; ++y)
        for (int x = 0; x < kPlateSize; ++x) {
            const glm::vec2 uv((x + 0.5f + 1.0f / 3) / kPlateSize,
                               (y + 0.5f + 1.0f / 3) / kPlateSize);
            g.at(x, y) = lookUp(plate, filter, uv, Derivatives{step, 0, 0, step}, Border::Clamp);
        }
    return g;
}

// zoneplate.png: the shrunk zone plate by nearest, bilinear and trilinear (Tasks 20.1-20.4).
inline cg::Grid zonePlatePanels() {
    const Pyramid plate = mipPyramid(zonePlateTexture());
    return cg::sideBySide({shrunkPlate(plate, Filter::Nearest), shrunkPlate(plate, Filter::Bilinear),
                  shrunkPlate(plate, Filter::Trilinear)});
}

// The environment: a latitude-longitude map of 128 x 64 texels (made directly): a sky that
// brightens toward the zenith, a sun, a dark ground with a grid of bright lines.
inline cg::Grid environmentMap() {
    cg::Grid g(128, 64);
    const double pi = std::numbers::pi;
    for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < g.width; ++x) {
            const double u = (x + 0.5) / g.width, v = (y + 0.5) / g.height;
            const double lat = pi / 2 - v * pi, lon = (u - 0.5) * 2 * pi;
            double value = 0.35 + 0.5 * std::sin(std::max(lat, 0.0));
            if (lat < 0) value = (x % 16 == 0 || y % 8 == 0) ? 0.7 : 0.15;
            if (std::fabs(lat - 0.5) < 0.12 && std::fabs(lon - 0.8) < 0.12) value = 1.0;
            g.at(x, y) = value;
        }
    return g;
}

// The unit sphere at the origin seen from (0, 0, 3), the picture spanning [-1.1, 1.1]^2 at
// the sphere's distance: shade(p, n, view) gives each hit pixel's value; the background is 0.
template <typename Shade> cg::Grid spherePicture(const Shade& shade) {
    cg::Grid g(kSphereSize, kSphereSize, 0.0);
    const glm::dvec3 eye(0, 0, 3);
    for (int y = 0; y < kSphereSize; ++y)
        for (int x = 0; x < kSphereSize; ++x) {
            const glm::dvec3 target(((x + 0.5) / kSphereSize * 2 - 1) * 1.1,
                                    (1 - (y + 0.5) / kSphereSize * 2) * 1.1, 0);
            const glm::dvec3 d = glm::normalize(target - eye);
            const double b = glm::dot(eye, d), c = glm::dot(eye, eye) - 1;
            if (b * b - c < 0) continue;
            const glm::dvec3 p = eye + (-b - std::sqrt(b * b - c)) * d;
            g.at(x, y) = std::clamp(shade(p, glm::normalize(p), d), 0.0, 1.0);
        }
    return g;
}

// The sphere's parameterization: u around the y axis, v from the north pole; a point from it.
inline glm::dvec3 spherePoint(double u, double v) {
    const double phi = 2 * std::numbers::pi * u, theta = std::numbers::pi * v;
    return {std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi)};
}
inline glm::dvec2 sphereUV(glm::dvec3 p) {
    return {std::atan2(p.x, p.z) / (2 * std::numbers::pi),
            std::acos(std::clamp(p.y, -1.0, 1.0)) / std::numbers::pi};
}

// surfaces.png: the sphere (Tasks 20.5-20.7) coloured by noise, 1/2 + 1/2 noise(4 p); bump
// mapped by the height 0.04 noise(6 p), its slopes along your tangent frame (built from a small
// triangle of the parameterization around each point) by central differences, lit from the
// upper left; and mirror-reflecting the environment map (bilinear, wrapped).
inline cg::Grid surfacePanels() {
    const glm::dvec3 light = glm::normalize(glm::dvec3(-1, 1, 1));
    const auto height = [](glm::dvec3 p) { return 0.04 * perlinNoise(6.0 * p); };
    const cg::Grid sky = environmentMap();
    const cg::Grid colour = spherePicture(
        [](glm::dvec3 p, glm::dvec3, glm::dvec3) { return 0.5 + 0.5 * perlinNoise(4.0 * p); });
    const cg::Grid bumped = spherePicture([&](glm::dvec3 p, glm::dvec3 n, glm::dvec3) {
        const glm::dvec2 uv = sphereUV(p);
        const double du = 1e-3, dv = 1e-3;
        const std::array<glm::dvec3, 3> tri = {
            spherePoint(uv.x, uv.y), spherePoint(uv.x + du, uv.y), spherePoint(uv.x, uv.y + dv)};
        const TangentFrame f =
            tangentFrame(tri, {uv, uv + glm::dvec2(du, 0), uv + glm::dvec2(0, dv)}, n);
        const double e = 1e-4;
        const double dhdu = (height(p + e * f.tangent) - height(p - e * f.tangent)) / (2 * e);
        const double dhdv = (height(p + e * f.bitangent) - height(p - e * f.bitangent)) / (2 * e);
        return 0.05 + 0.9 * std::max(0.0, glm::dot(bumpedNormal(f, dhdu, dhdv), light));
    });
    const cg::Grid mirror = spherePicture([&](glm::dvec3, glm::dvec3 n, glm::dvec3 d) {
        const glm::dvec2 uv = latLong(reflectDirection(d, n));
        return bilinear(sky, glm::vec2(uv), Border::Wrap);
    });
    return cg::sideBySide({colour, bumped, mirror});
}

} // namespace texturing
