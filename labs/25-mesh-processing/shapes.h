// Lab 25-mesh-processing (given): the surfaces the driver, the study and the tests work on,
// made from their parameters so that each is exactly known: a sphere, a torus, plates with
// holes (genus 0, 1, 2...), an open tube, a grid, and a surface with noise added.
#pragma once
#include "mesh_processing.h"

#include <cstdint>

namespace mp {

// The icosahedron split `levels` times (every triangle into four), on the unit sphere:
// 20 * 4^levels triangles, closed, genus 0 (the framework's, cg/mesh.h).
using cg::icosphere;

// icosphere(levels) with bumps: each point moved along its normal by `height` times a product
// of sines (four bumps around, three up), the surface a QEM has something to keep.
TriMesh bumpySphere(int levels, double height = 0.15);

// A torus of n x m quads (two triangles each), radii 1 and 0.4: closed, genus 1.
TriMesh torus(int n, int m);

// The surface of a plate of w x h unit cubes, one thick, with the cubes at `holes` (x, y cells)
// taken out: a closed surface of genus holes.size() (holes must not touch each other or the
// rim). Its quads are cut into triangles; vertices are shared.
TriMesh plate(int w, int h, const std::vector<glm::ivec2>& holes);

// An open tube of n x m quads around the z axis: two boundary loops of n, genus 0.
TriMesh tube(int n, int m);

// An nx x ny grid of squares in z = 0, facing +z, each cut along its diagonal (i, j)-(i+1, j+1);
// interior x positions nudged by `jitter` times a sine so that the grid is not regular.
TriMesh grid(int nx, int ny, double jitter = 0.0);

// The mesh with each position moved by up to `amplitude` along each axis, by a hash of the
// vertex index and the seed (the same for every run).
TriMesh withNoise(TriMesh mesh, double amplitude, std::uint32_t seed = 1);

} // namespace mp
