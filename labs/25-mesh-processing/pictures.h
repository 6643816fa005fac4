// Lab 25-mesh-processing (given): the pictures the driver writes and the image tests compare,
// made from your functions' results.
#pragma once
#include "cg/camera.h"
#include "cg/image.h"
#include "mesh_processing.h"

#include <vector>

namespace mp {

constexpr int kPictureSize = 192; // pixels, each panel's side

// The camera the pictures see a mesh from: cg::frameMesh from the front and a little above,
// the longest side of the mesh's box filling about 0.85 of the view.
cg::Camera meshCamera(const TriMesh& mesh);

// The mesh from `camera`, flat shaded with its edges (cg::renderMesh).
cg::Image meshPicture(const TriMesh& mesh, const cg::Camera& camera, int size = kPictureSize);

// The triangles coloured by when they are drawn in `order` (the mesh's own triangles in some
// order): the first blue, then through green and yellow to red, shaded as meshPicture shades.
cg::Image orderPicture(const TriMesh& mesh, const std::vector<glm::ivec3>& order,
                       const cg::Camera& camera, int size = kPictureSize);

// Several pictures side by side on a white background, 4 pixels apart: cg::sideBySide
// (cg/mesh.h).
using cg::sideBySide;

// lod.png: the mesh, and simplifyQem's result at 10% and at 1% of its triangles.
cg::Image lodPicture(const TriMesh& mesh, int size = kPictureSize);

// The noisy surface smooth.png starts from: bumpySphere(3) with noise of 0.03.
TriMesh noisySphere();
// smooth.png: noisySphere(), then 10 steps of smooth with lambda 0.5, uniform and cotangent.
cg::Image smoothPicture(int size = kPictureSize);

// The sheet deform.png bends: grid(24, 8) with ripples in z (0.25 high); its left column of
// vertices and its right column anchored where they are, its middle column (x = 12) lifted by 5.
TriMesh rippledSheet();
std::vector<Anchor> bendAnchors(const TriMesh& sheet);
// deform.png: the sheet, and reconstruct's surface from its own cotangent differential
// coordinates with bendAnchors (weight 1): the ripples ride over the hump.
cg::Image deformPicture(int size = kPictureSize);

// cache.png: bumpySphere(3)'s triangles in their order, and after reorderForCache (cache of
// `cacheSize`), coloured by orderPicture.
cg::Image cachePicture(int cacheSize, int size = kPictureSize);

} // namespace mp
