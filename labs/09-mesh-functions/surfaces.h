// Lab 09-mesh-functions: the given surfaces (read, not edited). A mesh with texture
// coordinates from an OBJ file (the kit's mesh reader, which checks every line before
// tinyobjloader reads it), a cylinder with its seam, the texture the pictures use, and the
// smooth function the grids and the study sample.
#pragma once
#include "mesh_functions.h"

#include <string>

namespace meshfn {

const char* diagonalName(Diagonal d); // "rising", "falling", "adaptive"

// An OBJ file's triangles with their texture coordinates, read by the kit's mesh reader
// (cg::readMeshFile, cg/mesh_io.h): v (x y z), vt (u v) and f lines whose corners are v/vt or
// v/vt/vn (1-based, or negative: counted back from the last), polygons cut into fans; equal
// texture coordinates share one entry of uvs. Throws cg::InputError naming the file and line: a
// number that is not finite, a line cut short, a face of fewer than 3 corners, a corner without
// a texture coordinate, an index out of range, a statement no mesh file has; and naming the
// file: no faces, or lines ('l'), which this lab does not read.
CornerMesh readCornerObj(const std::string& path);

// A cylinder of radius 1 around the y axis from y = -1 to 1, `around` columns of quads (each two
// triangles) and `rows` rows; u = i / around around it, v = (y + 1) / 2 up it. The positions of
// column `around` are those of column 0, its texture coordinates are not (u = 1 against u = 0):
// the seam of §9.5, facing +z.
CornerMesh cylinderMesh(int around, int rows);

// The texture of the pictures: size x size texels of an 8 x 8 board whose cells change hue
// with u and brightness with v (brighter up), so a flipped or squeezed texture shows. Linear RGB.
cg::Image uvTestTexture(int size);

// The smooth function the grids and the study sample: a ridge along the rising diagonal of the
// unit square, f(x, y) = exp(-8 (x - y)^2).
double ridge(glm::dvec2 p);

// The study's function: that ridge crossed by a narrower, lower one along the falling diagonal,
// max(ridge(p), 0.8 exp(-20 (x + y - 1)^2)), so that neither diagonal suits every cell.
double crossedRidges(glm::dvec2 p);

} // namespace meshfn
