// Lab 34-npr: the meshes the lab draws and the tests measure (given). Each is made exactly (its
// vertices from closed formulas), so that its contours, creases and bends are known in advance:
// a UV sphere and a torus about the z axis, a cube, a sphere's open cap, a folded sheet, a flat
// grid and a lathed vase; and OBJ files read through the kit's reader (tinyobjloader).
#pragma once
#include "cg/mesh.h"

#include <glm/vec2.hpp>
#include <string>
#include <vector>

namespace npr {

// The unit sphere about the origin: `slices` around the z axis, `stacks` bands from the north
// pole (0, 0, 1) to the south pole. With an even number of stacks the equator is a ring of
// vertices. Triangles counter-clockwise seen from outside.
cg::TriMesh uvSphere(int slices, int stacks);

// The upper `stacks` bands of uvSphere(slices, 2 * stacks): a hemisphere, open at the equator.
cg::TriMesh hemisphere(int slices, int stacks);

// The torus about the z axis: major radius R, minor radius r, `major` segments around the
// axis and `minor` around the tube. Ring j of the tube is at angle 2 pi j / minor from the
// outer equator (j = 0: radius R + r, z = 0); with minor divisible by 4 the outer and inner
// equators (radius R - r) are rings of vertices.
cg::TriMesh torus(double R, double r, int major, int minor);

// The cube [-1, 1]^3: 8 vertices, each square face cut into two triangles along a diagonal.
cg::TriMesh cube();

// An n x n grid of squares (two triangles each) over [-1, 1]^2 in the plane z = 0, facing +z.
cg::TriMesh flatGrid(int n);

// Two unit squares sharing the edge x = 0 (from y = 0 to y = 1), facing +z where flat; the
// half x > 0 is lifted by `foldDegrees` about that edge (positive: up towards the normal, so the
// fold is a valley seen from the front; negative: a ridge).
cg::TriMesh foldedSheet(double foldDegrees);

// A surface of revolution about the y axis: the profile's points (radius, height), from the
// bottom up, turned through `slices` steps. A profile point of radius 0 is one vertex (a pole);
// the ends of the profile at a radius > 0 are left open.
cg::TriMesh lathe(const std::vector<glm::dvec2>& profile, int slices);

// The vase of data/vase.obj: lathe(vaseProfile(), 48).
std::vector<glm::dvec2> vaseProfile();

// Reads an OBJ or PLY file (the kit's reader, cg::readMeshFile) as an indexed mesh: corners at
// the same position are one vertex. Throws cg::InputError naming the file (and line where there is
// one) for a malformed file, and for a mesh whose lines this lab cannot draw: an edge shared by
// three or more triangles, or a degenerate triangle.
cg::TriMesh readMesh(const std::string& path);

} // namespace npr
