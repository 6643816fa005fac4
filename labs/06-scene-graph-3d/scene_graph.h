// Lab 06-scene-graph-3d (given): a 3D scene graph of reusable components, the reflectance
// model of WPF (ambient, diffuse, specular) and three ways of shading a triangle. Book chapter
// 6, "Introduction to Fixed-Function 3D Graphics and Hierarchical Modeling" (§6.2-6.6).
//
// Your functions are the ones declared under "Task 06.N" below; scene_graph.cpp is your file.
// The rest of the lab (the scene file, the meshes, the pictures) is given: scene_file.h and
// renderer.h.
#pragma once
#include "cg/todo.h"

#include <array>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

namespace scene3d {

using Colour = glm::dvec3; // linear RGB, each channel in [0, 1] for a material or a light

// ---------------------------------------------------------------- the scene graph (§6.6)

// A part's placement in its parent's coordinates, WPF's transform group in its usual order:
// first scale (about the origin, per axis), then rotate (about `axis` through the origin, by
// `angleDegrees`, counter-clockwise looking down the axis), then translate.
struct Transform {
    glm::dvec3 scale{1.0};
    glm::dvec3 axis{0.0, 1.0, 0.0}; // need not be unit; ignored when angleDegrees is 0
    double angleDegrees = 0.0;
    glm::dvec3 translate{0.0};
};

// One child of a component: a mesh drawn in a material, or another component (reused: the same
// component may be a part of many components, and of one component many times).
struct Part {
    Transform transform;
    int mesh = -1;      // index into the scene's meshes, or -1
    int material = -1;  // index into the scene's materials (with a mesh), or -1
    int component = -1; // index into SceneGraph::components (instead of a mesh), or -1
};

// A named group of parts in its own coordinates (WPF's Model3DGroup).
struct Component {
    std::string name;
    std::vector<Part> parts;
};

// Components may only use components listed before them, so the graph has no cycles; `root`
// is the one the scene draws.
struct SceneGraph {
    std::vector<Component> components;
    int root = -1;
};

// One mesh as the picture draws it: which mesh, in which material, placed by `world` (its
// object coordinates to world coordinates).
struct Instance {
    int mesh = -1;
    int material = -1;
    glm::dmat4 world{1.0};
};

// ---------------------------------------------------------------- lights and materials (§6.5)

struct DirectionalLight {
    glm::dvec3 direction{0.0, -1.0, 0.0}; // the way the light travels (towards the scene)
    Colour colour{1.0};
};

struct PointLight {
    glm::dvec3 position{0.0};
    Colour colour{1.0};
    // WPF's attenuation: the light's colour is divided by constant + linear d + quadratic d^2,
    // d the distance from the light.
    double constant = 1.0, linear = 0.0, quadratic = 0.0;
};

struct Lighting {
    Colour ambient{0.0}; // the ambient light
    std::vector<DirectionalLight> directional;
    std::vector<PointLight> point;
};

// A texture: texels row by row from the top, texel (i, j) at texels[j * width + i]. Texture
// coordinates (u, v) put (0, 0) at the texture's lower left corner, (1, 1) at its upper right.
enum class TextureMode {
    Stretch, // the whole texture once over u, v in [0, 1]; outside, the nearest edge texel
    Tile,    // `tiles` copies across [0, 1] in each direction, repeating forever
};
struct Texture {
    int width = 0, height = 0;
    std::vector<Colour> texels;
    TextureMode mode = TextureMode::Stretch;
    double tiles = 1.0; // Tile: copies per unit of u and of v (> 0)
};

// WPF's materials, as one: the diffuse colour (also what the ambient light reflects), the
// specular colour and its power; an optional texture multiplies the diffuse colour.
struct Material {
    Colour diffuse{0.8};
    Colour specular{0.0};
    double specularPower = 1.0; // > 0: larger is a smaller, sharper highlight
    int texture = -1;           // index into the scene's textures, or -1
};

// ---------------------------------------------------------------- shading (§6.3)

enum class Shading {
    Flat,    // one colour per triangle: the model at its centroid with its face normal
    Gouraud, // the model at the corners with their normals; the colours interpolated
    Phong,   // the normals (and positions) interpolated; the model at every pixel
};

// A corner of a triangle in world coordinates.
struct Corner {
    glm::dvec3 position;
    glm::dvec3 normal; // unit, or zero where the corner has no normal
};

// What a pixel sees: a triangle, the barycentric weights of its corners at the pixel (they
// sum to 1), its material (with the texture already multiplied into the diffuse colour at
// this pixel) and the eye.
struct SurfaceSample {
    std::array<Corner, 3> corners;
    std::array<double, 3> weights;
    Material material;
    glm::dvec3 eye;
};

// ---------------------------------------------------------------- your tasks

// Task 06.1 (§6.6.3): the matrix of a part's transform, translate * rotate * scale, in double.
glm::dmat4 localMatrix(const Transform& transform);

// Task 06.2 (§6.6.2-6.6.4): every mesh the graph draws, depth first in the order the parts are
// listed, with its world matrix: the product of the matrices from `rootWorld` down to the part
// (the parent's on the left). A component used three times gives its meshes three times.
std::vector<Instance> flatten(const SceneGraph& graph,
                              const glm::dmat4& rootWorld = glm::dmat4(1.0));

// Task 06.3 (§10.12): the matrix that carries normals along with `world`: the cofactor matrix
// of world's upper-left 3 x 3 block M (det(M) times the inverse transpose of M, where that
// exists; its columns are cross products of M's columns). It maps a x b to (M a) x (M b), so it
// is defined for every M, a zero scale too.
glm::dmat3 normalMatrix(const glm::dmat4& world);

// Task 06.3: a normal carried by `normals` (a normalMatrix), made unit; zero where it has no
// length left (a normal squashed by a zero scale), never NaN.
glm::dvec3 transformNormal(const glm::dmat3& normals, const glm::dvec3& normal);

// Task 06.4 (§6.3.2): the unit normal of the triangle p0 p1 p2, counter-clockwise seen from its
// front; zero for a triangle of no area.
glm::dvec3 faceNormal(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2);

// Task 06.4 (§6.3.2): one normal per vertex: the sum of the unnormalized face normals
// (p1 - p0) x (p2 - p0) of the triangles that share it (so each weighs by its area), made unit;
// zero for a vertex in no triangle of any area. A vertex shared by faces looks smooth there; a
// mesh whose faces share no vertices looks faceted.
std::vector<glm::dvec3> vertexNormals(const std::vector<glm::dvec3>& positions,
                                      const std::vector<glm::ivec3>& triangles);

// Task 06.5 (§6.5.2-6.5.3): the colour the model reflects towards `eye` from `point` with unit
// normal `normal` (zero: ambient only):
//   ambient * diffuse
//   + sum over lights of  colour_L * diffuse * max(0, n . l)
//                       + colour_L * specular * max(0, r . v)^power   (only where n . l > 0)
// with l the unit direction to the light, v to the eye, r = 2 (n . l) n - l the mirror of l
// about n, and colour_L attenuated for a point light. Not clamped.
Colour reflectance(const Material& material, const Lighting& lighting, const glm::dvec3& point,
                   const glm::dvec3& normal, const glm::dvec3& eye);

// Task 06.6 (§6.3.1; Phong: §33.5): the colour of one pixel of a triangle, shaded the way `shading`
// says.
Colour shade(Shading shading, const SurfaceSample& sample, const Lighting& lighting);

// Task 06.7 (§6.4.1-6.4.2): the texel that (u, v) lands in (nearest, no filtering), stretched
// or tiled as the texture's mode says.
Colour texel(const Texture& texture, const glm::dvec2& uv);

} // namespace scene3d
