// Lab 03-durer: an ancient renderer made modern (book chapter 3, §3.1-3.5).
//
// Dürer's perspective machine, in code: the eye sits at the origin and looks along +z; a point
// (x, y, z) of the model is seen where the ray from the eye through it crosses the picture
// plane z = 1. We draw only the model's edges, on graph paper, as Dürer's assistant did.
//
// This header is given: read it, don't edit it. You write the functions in durer.cpp.
#pragma once
#include "cg/canvas.h"
#include "cg/error.h"
#include "cg/todo.h" // CG_TODO, in the starter
#include <fstream>
#include <glm/glm.hpp>
#include <istream>
#include <string>
#include <vector>

namespace durer {

// A wireframe model in camera coordinates: vertices and the edges that join them (§3.3).
struct Model {
    std::vector<glm::vec3> vertices; // camera space, same units as the picture plane's distance
    std::vector<glm::ivec2> edges;   // pairs of indices into vertices, 0-based
};

// The part of the picture plane z = 1 that becomes the picture: [min.x, max.x] x [min.y, max.y].
struct ViewSquare {
    glm::vec2 min{-1.0f, -1.0f};
    glm::vec2 max{1.0f, 1.0f};
};

// Points nearer the eye than this are cut away before projection (Task 03.3).
constexpr float kNearZ = 1e-3f;

// Task 03.1 (§3.3): where the ray from the eye through p crosses the plane z = 1. Needs z > 0.
glm::vec2 projectToPicturePlane(glm::vec3 p);

// Task 03.2 (§3.3, Eq. 3.3): a point q of the picture plane to the unit square [0,1]^2, x flipped
// because the viewer looks along +z (so +x is on the viewer's left). view.min.x lands on u = 1,
// view.max.x on u = 0; view.min.y on v = 0, view.max.y on v = 1.
glm::vec2 viewSquareToUnit(glm::vec2 q, const ViewSquare& view);

// Task 03.3 (§3.3.1, Inline Exercise 3.4): keeps the part of ab with z >= nearZ, moving the
// endpoint with z < nearZ onto the plane z = nearZ (its z exactly nearZ). Returns false,
// leaving a and b as they were, when nothing is left.
bool clipToNearPlane(glm::vec3& a, glm::vec3& b, float nearZ = kNearZ);

// Task 03.3 (§3.3): draws every edge of the model on the canvas. A picture vertex is the unit
// square point scaled to the paper: (u * canvas.widthMm(), v * canvas.heightMm()).
void drawEdgeTable(const Model& model, const ViewSquare& view, cg::Canvas& canvas);

// Task 03.4 (§3.5): reads the tagged model format (nVerts:, vertTable:, nEdges:, edgeTable:,
// '#' comments), with rows bare or numbered from 0 as in the book. Throws
// cg::InputError(fileName, line, message) on any malformed input.
Model parseModel(std::istream& in, const std::string& fileName);

// Task 03.5 (§3.5): frame `frame` of `frameCount` of a turntable: the model turned about the
// vertical line (parallel to y) through the centre of its bounding box, by 2*pi*frame/frameCount
// radians: the right-handed rotation about +y, so a quarter turn takes +x to -z.
Model turntableFrame(const Model& model, int frame, int frameCount);

// Given: opens a model file and parses it.
inline Model readModelFile(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw cg::InputError(path + ": cannot open model file");
    return parseModel(in, path);
}

} // namespace durer
