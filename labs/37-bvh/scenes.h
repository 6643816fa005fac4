// Lab 37-bvh (given): the triangles and the rays the driver, the tests, the study and the
// benchmark share, all made here from a seed (nothing is downloaded): a scan-sized bumpy
// sphere, random triangle soups, random rays, a camera's primary rays and diffuse bounces.
#pragma once
#include "accel.h"

#include <cg/camera.h>
#include <cstdint>
#include <optional>
#include <vector>

namespace accel {

// A unit sphere displaced by a few octaves of waves (radius 1 +- 0.1), as a UV grid of about
// `triangles` triangles (2 nu nv with nu = 2 nv): a stand-in for a scanned statue. Its pole
// rows hold triangles of zero area, as a scan's mesh often does.
Triangles bumpySphere(int triangles);

// n triangles with corners within `size` of a centre uniform in [-1, 1]^3.
Triangles randomTriangles(int n, float size, std::uint64_t seed);

// n rays from uniform points of `from` towards uniform points of `to`, direction unit length.
std::vector<Ray> randomRays(int n, const Box& from, const Box& to, std::uint64_t seed);

// The camera the pictures and the benchmark look at the bumpy sphere with.
cg::Camera sphereCamera();

// One ray per pixel centre, row by row from the top (cg::eyeRayThrough), unit directions.
std::vector<Ray> primaryRays(const cg::Camera& camera, int width, int height);

// One cosine-distributed bounce from each primary hit, off the side the ray came from, leaving
// the surface by tMin = 1e-4 (the scene's size is about 1): incoherent rays, as a path tracer
// casts. Rays that missed make none.
std::vector<Ray> diffuseRays(const Triangles& triangles, const std::vector<Ray>& primary,
                             const std::vector<std::optional<Hit>>& hits, std::uint64_t seed);

} // namespace accel
