// Lab 09-mesh-functions: the pictures and the study (given; they call your functions).
#pragma once
#include "mesh_functions.h"
#include "surfaces.h"

#include <filesystem>

namespace meshfn {

// A hexagon of six triangles around a centre, with a colour at each vertex, extended over the
// plane by Task 09.2 (its edges where a weight is near 0): size x size pixels, white outside.
cg::Image interpolationPicture(int size);

// Three triangles filled by Task 09.3's scanlines from their corners' colours, size x size.
cg::Image scanlinePicture(int size);

// The ridge (surfaces.h) over an n x n grid cut along `diagonal` (Task 09.4), extended by
// Task 09.1's weights, as a colour ramp with the triangles' edges: size x size pixels.
cg::Image gridPicture(int n, Diagonal diagonal, int size);

// §9.3.1 in four panels of `panel` pixels: one square with 1 at two opposite corners and 0 at
// the others, cut along each diagonal (a ridge, then a valley), and the ridge on a 5 x 5 grid
// cut along each.
cg::Image diagonalsPicture(int panel);

// A mesh with texture coordinates (Tasks 09.5 and 09.6) from `direction`, textured by
// uvTestTexture(64) and lit by a light at the eye: width x height pixels, white behind.
cg::Image texturedPicture(const CornerMesh& mesh, int width, int height, glm::dvec3 direction);

// The value at p in [0, 1]^2 of the vertex values extended over a grid from triangulateGrid(n,
// ...): p's cell's two triangles (2k and 2k + 1), Task 09.1's weights in the one that holds it.
double gridValue(const PlanarMesh& grid, int n, const std::vector<double>& values, glm::dvec2 p);

// --study: crossedRidges on grids of 2 to 64 cells a side, by the nearest vertex's value and
// linearly over each of the three triangulations: RMS and largest error against the function
// itself, and time; study.csv, study.png.
void runStudy(const std::filesystem::path& out, bool quiet);

} // namespace meshfn
