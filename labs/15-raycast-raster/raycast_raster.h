// Lab 15: the chapter's renderer twice, on one scene (Chapter 15).
//   The ray caster loops over pixels, then triangles (§15.4).
//   The rasterizer loops over triangles, then pixels (§15.6).
// Both shade the same points the same way, so they make the same picture.
// Tasks 15.1-15.8 are in raycast_raster.cpp; renderer.h drives them.
#pragma once
#include <cg/scene.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <limits>
#include <optional>
#include <vector>

namespace lab15 {

// ---- Ray casting (§15.4) ---------------------------------------------------------------

// P(t) = origin + t * direction; the direction need not be of unit length.
// Real is double for rendering; the study instantiates float too.
template <typename Real>
struct Ray {
    glm::vec<3, Real> origin;
    glm::vec<3, Real> direction;
};

template <typename Real>
struct TriangleHit {
    Real t;      // the hit is at origin + t * direction, t > 0
    Real b1, b2; // barycentric weights of vertices 1 and 2 (vertex 0 has 1 - b1 - b2)
};

// Task 15.1: the primary ray through image point (x, y) of a width x height image.
// (0, 0) is the top-left corner of the image, so pixel (i, j) has its centre at
// (i + 0.5, j + 0.5), and y grows downwards.
Ray<double> eyeRay(const cg::Camera& camera, int width, int height, double x, double y);

// Task 15.2: the first intersection of the ray with triangle (p0, p1, p2), from either side, at
// t > 0, or nothing. Watertight: a ray through a shared edge or vertex of a closed mesh hits
// at least one of the triangles that share it. A triangle of zero area is never hit.
template <typename Real>
std::optional<TriangleHit<Real>> intersectTriangle(const Ray<Real>& ray,
                                                   const glm::vec<3, Real>& p0,
                                                   const glm::vec<3, Real>& p1,
                                                   const glm::vec<3, Real>& p2);

// Task 15.3: the radiance reflected towards the eye from one point light, ignoring shadows.
// `point` is on the surface, `normal` its unit normal on the viewer's side, `toEye` the unit
// direction to the eye.
glm::vec3 shadePointLight(const cg::PointLight& light, const cg::Material& material,
                          const glm::dvec3& point, const glm::dvec3& normal,
                          const glm::dvec3& toEye);

// Task 15.4: where a shadow ray leaving a hit point must start so that it does not hit the
// surface it leaves, at any distance from the origin. `normal` is the unit geometric normal on
// the side the ray leaves towards.
glm::dvec3 shadowRayOrigin(const glm::dvec3& point, const glm::dvec3& normal);

// ---- Rasterization (§15.6) -------------------------------------------------------------

// Screen positions in fixed point: 1/256 of a pixel.
constexpr int kSubpixelBits = 8;
struct FixedPoint {
    int64_t x, y;
};
inline FixedPoint toFixedPoint(const glm::dvec2& screen) { // the nearest 1/256 pixel
    return {std::llround(screen.x * (1 << kSubpixelBits)),
            std::llround(screen.y * (1 << kSubpixelBits))};
}

// Task 15.5: the edge function of the directed edge a -> b at p: twice the signed area of
// triangle (a, b, p), in units of (1/256 pixel)^2. With screen y pointing down, it is positive
// when p lies clockwise of the edge, as seen on the screen.
int64_t edgeFunction(FixedPoint a, FixedPoint b, FixedPoint p);
// Task 15.5: whether a -> b is a top or a left edge of a triangle whose edge functions are
// positive inside (the top-left fill rule: a pixel centre on an edge belongs to the triangle
// only if the edge is a top or a left one).
bool isTopLeft(FixedPoint a, FixedPoint b);

// A vertex in clip space (§15.6.3), carrying its barycentric weights on the scene triangle it
// came from, so that attributes survive clipping.
struct ClipVertex {
    glm::dvec4 position; // clip coordinates (x, y, z, w)
    glm::dvec3 weights;  // on the original triangle's vertices 0, 1, 2
};

// Task 15.6: the part of a convex polygon where dot(plane, position) >= 0, in the same order
// (Sutherland-Hodgman against one plane, in homogeneous coordinates). The near plane is
// plane = (0, 0, 1, 1): z >= -w. An empty polygon gives an empty one.
std::vector<ClipVertex> clipToPlane(const std::vector<ClipVertex>& polygon,
                                    const glm::dvec4& plane);

// A vertex after the perspective divide and the viewport transform.
struct ScreenVertex {
    glm::dvec2 position; // pixels, (0, 0) the top-left corner, y down
    double depth;        // z / w in [-1, 1]: -1 on the near plane
    double invW;         // 1 / w, for perspective-correct interpolation
    glm::dvec3 weights;  // on the original scene triangle, as in ClipVertex
};

// The rasterizer's output: per pixel, the depth and which screen triangle covers it.
struct FrameBuffers {
    int width = 0, height = 0;
    std::vector<float> depth;      // z / w of the nearest fragment so far; starts at +infinity
    std::vector<int32_t> triangle; // index of that fragment's screen triangle; -1: none
    FrameBuffers(int w, int h) : width(w), height(h) { clear(); }
    void clear() {
        depth.assign(size_t(width) * size_t(height), std::numeric_limits<float>::infinity());
        triangle.assign(size_t(width) * size_t(height), -1);
    }
};

// Which pixel centres Task 15.7 tests: every one of the image (the loops of §15.6.1 as first
// written), or only those inside the triangle's bounding box, clamped to the image (§15.6.2).
// The two give the same buffers; the second costs what the triangle covers, not the image.
enum class PixelLoop { EveryPixel, BoundingBox };

// Task 15.7: rasterize one screen triangle with id `id`: for every pixel centre that `loop`
// visits and the triangle covers by the top-left rule, keep it if it is nearer than what the
// depth buffer holds. Either winding; zero area covers nothing.
void rasterizeTriangle(const std::array<ScreenVertex, 3>& triangle, int32_t id,
                       FrameBuffers& buffers, PixelLoop loop = PixelLoop::BoundingBox);

// Task 15.8: the weights on the original scene triangle at screen point p inside the screen
// triangle, interpolated perspective-correctly (§15.6.4).
glm::dvec3 perspectiveCorrectWeights(const std::array<ScreenVertex, 3>& triangle,
                                     const glm::dvec2& p);

} // namespace lab15
