// The two renderers of Chapter 15 around your functions (given; read, do not edit).
//   renderRaycast: for each pixel, for each triangle (§15.4).
//   renderRaster:  for each triangle, for each pixel (§15.6), shading afterwards per pixel.
// Both shade a visible point with shadePoint, so they differ only in how they find it.
#pragma once
#include "raycast_raster.h"

#include <cg/image.h>
#include <cg/parallel.h>
#include <functional>
#include <optional>

namespace lab15 {

struct RenderOptions {
    int width = 256, height = 192; // pixels
    bool shadows = true;           // cast shadow rays
    bool quiet = false;            // no progress bar
    // Called as each tile of the image is finished (the --window viewer), from any thread.
    std::function<void(const cg::Image&, const cg::Tile&)> tileDone;
};

// The nearest hit of a ray among all the scene's triangles.
struct SceneHit {
    int triangle;      // index into scene.triangles
    double t;          // along the ray
    glm::dvec3 weights; // barycentric weights on the triangle's vertices
};
// How many tiles renderRaycast and renderRaster hand to tileDone.
int tileCount(const RenderOptions& options);

std::optional<SceneHit> closestHit(const cg::Scene& scene, const Ray<double>& ray);

// Whether anything lies between `from` and `to` (exclusive): a shadow ray.
bool occluded(const cg::Scene& scene, const glm::dvec3& from, const glm::dvec3& to);

// Radiance from a visible point of a triangle, given by its barycentric weights, seen from
// `eye`: every light's contribution, each tested by a shadow ray if shadows are on.
glm::vec3 shadePoint(const cg::Scene& scene, int triangle, const glm::dvec3& weights,
                     const glm::dvec3& eye, bool shadows);

// A triangle after projection and clipping, and the scene triangle it came from.
struct ScreenTriangle {
    std::array<ScreenVertex, 3> vertices;
    int sceneTriangle;
};
// §15.6.3: every scene triangle to screen space: transformed to clip space, clipped to the
// near plane (and to a guard band of 64 times the view window, so that fixed-point
// coordinates stay small), divided by w, and mapped to pixels with y down; a clipped polygon
// becomes a fan.
std::vector<ScreenTriangle> projectToScreen(const cg::Scene& scene, int width, int height);

cg::Image renderRaycast(const cg::Scene& scene, const RenderOptions& options);
cg::Image renderRaster(const cg::Scene& scene, const RenderOptions& options);

// The rasterizer's pass alone: rasterizeTriangle for each triangle in turn, its id its index,
// over every pixel or each one's bounding box (the study's comparison).
void rasterizeAll(const std::vector<ScreenTriangle>& triangles, FrameBuffers& buffers,
                  PixelLoop loop = PixelLoop::BoundingBox);

} // namespace lab15
