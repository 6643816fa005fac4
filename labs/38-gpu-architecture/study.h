// Lab 38's measurements (given): what the driver prints and what --study sweeps.
#pragma once
#include "render.h"

#include <array>
#include <string>
#include <vector>

namespace gpu {

// The texels a textured screen fetches, in the order the rasterizer shades its pixels (tile
// by tile, quad by quad, the four lanes of a quad together): a `screen` x `screen` square
// showing a `texture` x `texture` texture at one texel per pixel, turned by `degrees` about
// the centre, wrapping at the texture's edges.
std::vector<std::array<int, 2>> texelWalk(int screen, int texture, double degrees, int tileSize);

// The hit rate of `walk` through a cache, texels of 4 bytes stored in `layout`.
double hitRate(Layout layout, const std::vector<std::array<int, 2>>& walk, int texture,
               const CacheConfig& cache);

// A scene of `count` random triangles of about `area` pixels each on a width x height screen
// (the study's and the benchmark's), each at its own depth, seeded.
Scene randomScene(int width, int height, int count, double area, uint64_t seed);

// The branchy shader of the divergence measurement: a checkerboard of cells `cell` pixels
// wide over a width x height screen decides the branch; lanes are pixels in quad order
// (tile by tile as the rasterizer runs), so a group of lanes is a few neighbouring quads.
std::vector<bool> checkerBranch(int width, int height, int cell, int tileSize);

// --study: study.csv/png (tile size against time and memory), study_cache.csv/png (miss
// rate against cache size per layout) and study_divergence.csv; medians of several runs.
void runStudies(const std::string& outDir, bool quiet);

} // namespace gpu
