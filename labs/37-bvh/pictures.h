// Lab 37-bvh (given): what the driver draws through any structure, one ray per pixel centre
// (scenes.h's primaryRays): the surface, flat-shaded, and a heat map of the work per pixel.
#pragma once
#include "query.h"

#include <cg/camera.h>
#include <cg/image.h>

namespace accel {

// Each pixel's closest hit, shaded by |cos| between the ray and the triangle's normal (0.15
// ambient); white where nothing is hit. Depends only on which triangle each ray hits.
cg::Image shadedPicture(const RayQuery& query, const Triangles& triangles, const cg::Camera& camera,
                        int width, int height);

// Nodes (or cells) visited plus triangles tested by each pixel's closest-hit query, on a fixed
// ramp: black 0, blue, red, yellow, white at kHeatMax and above. Its mean is `meanWork`.
constexpr double kHeatMax = 100;
cg::Image heatMap(const RayQuery& query, const cg::Camera& camera, int width, int height,
                  double* meanWork = nullptr);

} // namespace accel
