// Lab 27-brdfs (given): the sphere gallery, one sphere per model under one light and a
// constant sky, rendered with your sampling routines: at each pixel's sphere point, directions
// wi drawn by brdf::sample, each weighted f cos / pdf, see the sky or the light (or another
// sphere, which blocks it). One bounce, no paths: the picture shows the BRDFs, nothing else.
#pragma once
#include "cg/stats.h"
#include "material.h"
#include <cstdint>
#include <vector>

namespace brdf {

// The gallery's materials, left to right: Lambertian, Phong, Blinn-Phong, Cook-Torrance,
// Oren-Nayar, all with the given roughness (albedo 0.8, f0 0.9).
std::vector<Material> galleryMaterials(double roughness);

// The picture (width x height pixels, height = width / 4 for round spheres), spp samples per
// pixel, and each pixel's variance (cg::ImageEstimate). Deterministic for a seed: every pixel's
// numbers come from cg::Rng::forPixel. A progress bar on a terminal unless quiet.
cg::ImageEstimate renderGallery(const std::vector<Material>& materials, int width, int height,
                                int spp, uint64_t seed, bool quiet = true);

} // namespace brdf
