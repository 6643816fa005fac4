// Lab 24-implicits (given): the lab's three pictures of a scene, drawn through your functions:
// the contour of a slice by marching squares (Task 24.1), the marched mesh through cg/mesh.h
// (Task 24.2; the scene's field needs Task 24.3), and the sphere-traced surface shaded by the
// gradient's normals (Tasks 24.3-24.6).
#pragma once
#include "cg/camera.h"
#include "cg/canvas.h"
#include "cg/image.h"
#include "scene.h"

#include <glm/vec2.hpp>

namespace implicits {

// The camera of both 3D pictures: cg::frameMesh's, framing the scene's bounding box.
cg::Camera sceneCamera(const Scene& scene);

// The eye ray through the centre of pixel (x, y) of a width x height picture (y down).
Ray eyeRay(const cg::Camera& camera, int width, int height, int x, int y);

// The slice z = the middle of the bounds, gridded with `cells` cells along its longer side, and
// where it lies on paper: the longer side 90 mm, a margin of 5 mm around.
struct SliceFrame {
    Vec2 lo{0.0};
    double spacing = 1;
    int nx = 1, ny = 1; // cells
    double z = 0;       // the slice's plane
    float margin = 5, mmPerUnit = 1;
    float widthMm() const { return 2 * margin + float(nx * spacing) * mmPerUnit; }
    float heightMm() const { return 2 * margin + float(ny * spacing) * mmPerUnit; }
    glm::vec2 paper(Vec2 p) const {
        return {margin + float(p.x - lo.x) * mmPerUnit, margin + float(p.y - lo.y) * mmPerUnit};
    }
    Vec2 world(glm::dvec2 mm) const { return lo + (mm - double(margin)) / double(mmPerUnit); }
};
SliceFrame sliceFrame(const Scene& scene, int cells);

// The slice drawn on the canvas by the frame: the grid's lines in grey, the inside lattice
// points as blue dots, the contour by marching squares (Task 24.1) in black.
void drawSlice(cg::Canvas& canvas, const Scene& scene, const SliceFrame& frame);

// drawSlice on paper of the frame's size, about 100 mm wide.
cg::Canvas contourPicture(const Scene& scene, int cells);
constexpr float kContourPixelsPerMm = 2.5f;

// The marched mesh of the scene's grid with `cells` cells along its longest side, drawn by
// cg::renderMesh (flat facets, edges, back faces blue).
cg::Image meshPicture(const cg::TriMesh& mesh, const Scene& scene, int width, int height);

// The sphere-traced surface: one ray per pixel by traceSurface with the scene's Lipschitz
// bound, through the bounds box only, shaded by surfaceNormal (Task 24.4) with a light at the eye,
// max(0, n . -d), in the mesh picture's colours: the front orange, a normal facing away from the
// eye blue.
struct Traced {
    cg::Image image;
    double meanSteps = 0; // per ray
    int hits = 0;
};
Traced tracedPicture(const Scene& scene, int width, int height, double minStep = 1e-4);

} // namespace implicits
