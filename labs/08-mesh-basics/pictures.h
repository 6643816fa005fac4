// Lab 08-mesh-basics (given): the pictures the driver writes and the image tests compare, made
// from your functions' results, and the demonstration edits that call your collapse and swap.
#pragma once
#include "cg/camera.h"
#include "cg/canvas.h"
#include "cg/image.h"
#include "cg/mesh_io.h"
#include "mesh_basics.h"

#include <string>
#include <vector>

namespace mb {

constexpr int kPictureSize = 256; // pixels, the mesh pictures' side

// The file's "l" lines as a 1D mesh in the plane (x and y of each vertex; z is dropped).
// Throws cg::InputError naming the file when it has no "l" line.
Polyline polylineFromFile(const cg::MeshFile& file, const std::string& path);

// The polyline on graph paper (x and y in units, 4 mm each): its segments, every vertex a small
// grey dot and the `boundary` vertices large red ones.
cg::Canvas polylinePicture(const Polyline& line, const std::vector<int>& boundary);

// The camera the pictures see a mesh from: cg::frameMesh from the side the mesh's bounding box
// is thinnest along, tilted.
cg::Camera meshCamera(const TriMesh& mesh);

// The mesh from `camera`, its edges in black and the `marked` ones (vertex pairs, either way
// round) red and wide; the back of a triangle is blue.
cg::Image meshPicture(const TriMesh& mesh, const cg::Camera& camera,
                      const std::vector<glm::ivec2>& marked = {}, int size = kPictureSize);

// Shortest first, collapses edges to their midpoints (collapseEdge) until at most `keep` of the
// triangles are left or no edge may collapse; returns how many collapsed. A progress bar on a
// terminal unless quiet.
int simplify(TriMesh& mesh, double keep, bool quiet = true);

// Swaps every interior edge whose swap gives a shorter edge (swapEdge), pass after pass until no
// swap does (each one shortens an edge, so it ends); returns how many were swapped.
int swapToShorter(TriMesh& mesh);

// Several pictures side by side on a white background, 4 pixels apart: cg::sideBySide
// (cg/mesh.h).
using cg::sideBySide;

} // namespace mb
