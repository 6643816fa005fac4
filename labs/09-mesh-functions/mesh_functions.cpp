// Lab 09-mesh-functions: your file. Book chapter 9, "Functions on Meshes" (§9.2-9.6).
//
// Tasks, in order (handouts/09-mesh-functions.md has the details and the pictures):
//   09.1 barycentricWeights     signed-area ratios of a point in a triangle
//   09.2 locate, extend         the triangle holding a point; the piecewise-linear extension
//   09.3 scanlineTriangle       interpolation along the edges, then along each span
//   09.4 triangulateGrid        a grid cut along one diagonal or the other, or by the data
//   09.5 splitSeams             one vertex per (position, texture coordinate) pair
//   09.6 textureCoordinate, sampleTexture   uv at a hit; bilinear lookup, v up, repeating
//
// Each CG_TODO throws "not implemented" until you replace it with your code.
#include "mesh_functions.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

namespace meshfn {

// Task 09.1 (§9.2, §9.2.1): signed areas of (p, b, c), (p, c, a), (p, a, b) over that of (a, b, c).
glm::dvec3 barycentricWeights(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
    CG_TODO(
        "Task 09.1: signed areas of (p, b, c), (p, c, a), (p, a, b), each over that of (a, b, c)");
}

// Task 09.2 (§9.2): the first triangle whose weights are all >= 0.
Location locate(const PlanarMesh& mesh, glm::dvec2 p) {
    CG_TODO("Task 09.2: the first triangle (skipping zero-area ones) whose weights are all >= 0");
}

// Task 09.2 (§9.2, §9.3): the corners' values weighted by p's weights.
std::optional<glm::dvec3> extend(const PlanarMesh& mesh, const std::vector<glm::dvec3>& values,
                                 glm::dvec2 p) {
    CG_TODO("Task 09.2: the located triangle's corner values weighted by the weights");
}

// Task 09.3 (§9.2.2): along the long edge and the short edge the row crosses, then across.
void scanlineTriangle(ValueImage& image, const std::array<glm::dvec2, 3>& p,
                      const std::array<glm::dvec3, 3>& f) {
    CG_TODO("Task 09.3: per row, crossings of the long edge and the right short edge, then across "
            "the span");
}

// Task 09.4 (§9.3.1): two counter-clockwise triangles per cell, along the chosen diagonal.
PlanarMesh triangulateGrid(int n, Diagonal diagonal, const std::function<double(glm::dvec2)>& f) {
    CG_TODO("Task 09.4: (n + 1)^2 vertices, two counter-clockwise triangles per cell along the "
            "diagonal");
}

// Task 09.5 (§9.5): a new vertex the first time each (position, uv) pair is seen.
TexturedMesh splitSeams(const CornerMesh& mesh) {
    CG_TODO("Task 09.5: one new vertex per distinct (position index, uv index) pair, in order of "
            "first appearance");
}

// Task 09.6 (§9.6, §9.2): the corners' uvs weighted (1 - b1 - b2, b1, b2).
glm::dvec2 textureCoordinate(const TexturedMesh& mesh, int triangle, double b1, double b2) {
    CG_TODO("Task 09.6: the corners' uvs weighted (1 - b1 - b2, b1, b2)");
}

// Task 09.6 (§9.6.2): texel coordinates with v turned to rows from the top, then bilinear.
glm::vec3 sampleTexture(const cg::Image& texture, glm::dvec2 uv) {
    CG_TODO(
        "Task 09.6: x = u w - 1/2, y = (1 - v) h - 1/2, the four texels around, wrapped, bilinear");
}

} // namespace meshfn
