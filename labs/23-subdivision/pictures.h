// The lab's pictures (given): control meshes and Bézier patches handed to cg/mesh.h as
// triangles, and drawn from a camera that frames them.
#pragma once
#include "cg/image.h"
#include "cg/mesh.h"
#include "subdivision.h"

#include <vector>

namespace subdiv {

constexpr int kPictureSize = 160; // pixels, each side of one panel

// Each face as a fan of triangles from its first corner (cg::triangulatePolygons): the pictures
// draw the faces' sides only, not the diagonals a face is fanned along.
cg::TriMesh toTriMesh(const ControlMesh& mesh);

// A bumpy 3 x 3 field of bicubic patches over [-1.5, 1.5]^2 from one 10 x 10 grid of control
// points (neighbours share their boundary rows, so the field is continuous).
std::vector<BezierPatch> examplePatches();

// Each patch sampled on an (n + 1) x (n + 1) grid of (u, v) with Task 23.1, two triangles a cell.
cg::TriMesh tessellatePatches(const std::vector<BezierPatch>& patches, int n);

// The mesh from the lab's viewing direction, framed to fit, kPictureSize square unless told.
cg::Image meshPicture(const cg::TriMesh& mesh, int size = kPictureSize);

// The mesh after `levels` steps, with every vertex moved to its limit position (Task 23.7): the
// limit surface, sampled at the refined mesh's vertices.
ControlMesh limitMesh(const ControlMesh& mesh, int levels);

} // namespace subdiv
