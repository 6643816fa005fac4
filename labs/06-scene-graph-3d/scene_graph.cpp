// Lab 06-scene-graph-3d: your file. Book chapter 6, "Introduction to Fixed-Function 3D
// Graphics and Hierarchical Modeling" (§6.2-6.6).
//
// Tasks, in order (handouts/06-scene-graph-3d.md has the details and the pictures):
//   06.1 localMatrix        a part's transform as one matrix: translate * rotate * scale
//   06.2 flatten            the scene graph walked from its root: every mesh and its world matrix
//   06.3 normalMatrix       the cofactor matrix that carries normals; transformNormal
//   06.4 vertexNormals      face normals, and smooth vertex normals weighted by area
//   06.5 reflectance        WPF's model: ambient, diffuse and specular from every light
//   06.6 shade              flat, Gouraud and Phong shading of one pixel of a triangle
//   06.7 texel              a texture stretched once over a face, or tiled
//
// Each CG_TODO throws "not implemented" until you replace it with your code.
#include "scene_graph.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace scene3d {

// Task 06.1 (§6.6.3): scale first, then rotate about the axis, then translate; glm::scale,
// glm::rotate and glm::translate build each (the angle in radians).
glm::dmat4 localMatrix(const Transform& transform) {
    CG_TODO("Task 06.1: translate * rotate * scale");
}

// Task 06.2 (§6.6.2-6.6.4): walk the parts of the root depth first; a part's world matrix is
// its parent's world matrix times its own local matrix. A component met again is walked again.
std::vector<Instance> flatten(const SceneGraph& graph, const glm::dmat4& rootWorld) {
    CG_TODO("Task 06.2: walk the graph from its root, parent * local at each part");
}

// Task 06.3 (§10.12): the columns of the cofactor matrix are m1 x m2, m2 x m0, m0 x m1 for
// the columns m0, m1, m2 of the upper-left 3 x 3 block.
glm::dmat3 normalMatrix(const glm::dmat4& world) {
    CG_TODO("Task 06.3: the cofactor matrix of the upper-left 3 x 3 block");
}

// Task 06.3: multiply, then normalize unless nothing is left.
glm::dvec3 transformNormal(const glm::dmat3& normals, const glm::dvec3& normal) {
    CG_TODO("Task 06.3: carry the normal, then make it unit (or zero)");
}

// Task 06.4 (§6.3.2): the cross product of two edges, made unit.
glm::dvec3 faceNormal(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2) {
    CG_TODO("Task 06.4: the unit normal of the triangle (zero if it has no area)");
}

// Task 06.4 (§6.3.2): add each triangle's unnormalized normal to its three vertices, then
// normalize each sum.
std::vector<glm::dvec3> vertexNormals(const std::vector<glm::dvec3>& positions,
                                      const std::vector<glm::ivec3>& triangles) {
    CG_TODO("Task 06.4: sum the unnormalized face normals at each vertex, then normalize");
}

// Task 06.5 (§6.5.2-6.5.3): the ambient term, then for each light its direction l and colour
// at the point, the diffuse term and (facing the light only) the specular one.
Colour reflectance(const Material& material, const Lighting& lighting, const glm::dvec3& point,
                   const glm::dvec3& normal, const glm::dvec3& eye) {
    CG_TODO("Task 06.5: ambient + diffuse + specular from every light");
}

// Task 06.6 (§6.3.1, §33.5): Flat: the model once, at the centroid with faceNormal. Gouraud:
// at each corner with its normal, then the weights blend the three colours. Phong: blend the
// normals (and the positions), make the normal unit again, then the model at that point.
Colour shade(Shading shading, const SurfaceSample& sample, const Lighting& lighting) {
    CG_TODO("Task 06.6: flat, Gouraud or Phong shading of the pixel");
}

// Task 06.7 (§6.4.1-6.4.2): Tile: scale (u, v) by the tiles and keep the fraction (floor, so
// negative coordinates repeat too); Stretch: clamp to [0, 1]. Then the texel the point lands
// in: column floor(u * width), row floor((1 - v) * height) (row 0 is the top), clamped.
Colour texel(const Texture& texture, const glm::dvec2& uv) {
    CG_TODO("Task 06.7: the texel (u, v) lands in, stretched or tiled");
}

} // namespace scene3d
