// Lab 34-npr: a line drawing of a mesh (given): your edge sets from one view, the edges the
// eye cannot see left out (Embree, cg/raytrace.h), chained and projected onto graph paper
// (cg/canvas.h), each chain drawn as one filled stroke outline of yours.
#pragma once
#include "cg/camera.h"
#include "cg/canvas.h"
#include "npr.h"

#include <string>

namespace npr {

// The camera's viewer as a View: its eye (perspective) or its direction (orthographic).
View viewOf(const cg::Camera& camera);

// A camera that frames the mesh from azimuth and elevation in degrees: azimuth about the y
// axis from +z towards +x, elevation up from the xz plane, within (-90, 90).
cg::Camera orbitCamera(const cg::TriMesh& mesh, double azimuthDegrees, double elevationDegrees);

// The lines of one view (your Tasks 34.2-34.4): the contours, and the ridges and valleys at a
// threshold.
struct LineSet {
    Edges contours, ridges, valleys;
};
LineSet extractLines(const cg::TriMesh& mesh, const Edges& edges, const View& view,
                     double creaseRadians);

struct LineStyle {
    float canvasMm = 60;          // the square canvas's side
    double contourWidthMm = 0.9;  // contours and boundaries, black
    double featureWidthMm = 0.45; // ridges (dark red) and valleys (blue)
    double taper = 0.3;           // the share of each open stroke's length over which it narrows
    bool hiddenRemoved = true;    // leave out edges the eye does not see
};

// Where a world point lands on the canvas (mm, y up): the camera's projection, the canvas's
// square filling the view's smaller side... here the view is square.
glm::vec2 toCanvas(const cg::Camera& camera, const glm::dvec3& p, float canvasMm);

// The edges of `edges` whose midpoints the eye sees: no triangle between the eye and the
// midpoint (a ray cast for each, stopped 1e-4 of its length short).
Edges visibleEdges(const cg::TriMesh& mesh, const Edges& edges, const cg::Camera& camera);

// The drawing: each set's visible edges chained (your chainEdges), projected, and drawn as
// filled outlines (your strokeOutline) of the style's width and taper; valleys first, then
// ridges, then contours on top.
cg::Canvas drawLines(const cg::TriMesh& mesh, const cg::Camera& camera, const LineSet& lines,
                     const LineStyle& style = {});

} // namespace npr
