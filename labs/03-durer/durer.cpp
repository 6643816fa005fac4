// Lab 03-durer: your file. Book chapter 3, "An Ancient Renderer Made Modern" (§3.1-3.5).
//
// Tasks, in order (handouts/03-durer.md has the details and the pictures):
//   03.1 projectToPicturePlane  the ray from the eye through a point, met with the plane z = 1
//   03.2 viewSquareToUnit       flip x and normalize the view square to [0,1]^2 (Eq. 3.3)
//   03.3 clipToNearPlane,       cut edges at z = nearZ, then draw the edge table on graph paper
//        drawEdgeTable
//   03.4 parseModel             read the tagged model file, naming the line of any error
//   03.5 turntableFrame         turn the model about a vertical axis, one frame of an animation
//
// Each CG_TODO throws "not implemented" until you replace it with your code.
#include "durer.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace durer {

// Task 03.1 (§3.3): a point p = (x, y, z) with z > 0 is seen at (x/z, y/z) on the plane z = 1.
glm::vec2 projectToPicturePlane(glm::vec3 p) {
    CG_TODO("Task 03.1: divide x and y by z");
}

// Task 03.2 (§3.3, Eq. 3.3): flip x, then map the view square onto the unit square:
// view.min.x -> u = 1, view.max.x -> u = 0, view.min.y -> v = 0, view.max.y -> v = 1.
glm::vec2 viewSquareToUnit(glm::vec2 q, const ViewSquare& view) {
    CG_TODO("Task 03.2: flip x and normalize the view square to [0,1]^2");
}

// Task 03.3 (§3.3.1): projecting both ends of an edge and joining them is only right when the
// whole edge is in front of the eye. Keep the part with z >= nearZ; false if none is left.
bool clipToNearPlane(glm::vec3& a, glm::vec3& b, float nearZ) {
    CG_TODO("Task 03.3: clip segment ab to the half-space z >= nearZ");
}

// Task 03.3 (§3.3): for each edge (i, j): clip it, project both ends, map them to the unit
// square, scale to millimetres, and draw the segment on the canvas.
void drawEdgeTable(const Model& model, const ViewSquare& view, cg::Canvas& canvas) {
    CG_TODO("Task 03.3: draw every edge of the edge table");
}

// Task 03.4 (§3.5): the file is a sequence of tagged sections, '#' starting a comment:
//   nVerts: N      then vertTable: and N lines "x y z"
//   nEdges: M      then edgeTable: and M lines "i j"   (0-based vertex indices)
// A table's rows may also start with their row number, as the book prints them ("0 x y z",
// "0 i j"): from 0, in order, and then every row of that table or none of them.
// On any problem throw cg::InputError(fileName, lineNumber, "what is wrong").
Model parseModel(std::istream& in, const std::string& fileName) {
    CG_TODO("Task 03.4: read nVerts, vertTable, nEdges and edgeTable");
}

// Task 03.5 (§3.5): rotate every vertex by angle 2*pi*frame/frameCount about the vertical axis
// through the centre of the model's bounding box; the edges stay as they are.
Model turntableFrame(const Model& model, int frame, int frameCount) {
    CG_TODO("Task 03.5: turn the model about its vertical axis");
}

} // namespace durer
