// Lab 06-scene-graph-3d (given): the scene file and the meshes it names.
//
// A scene file is one statement a line, words separated by spaces, '#' to the end of a line a
// comment. Colours are linear RGB in [0, 1]; angles in degrees.
//
//   camera  EX EY EZ  TX TY TZ  FOV          eye, the point looked at, vertical field of view
//   ambient R G B                            the ambient light
//   directional  DX DY DZ  R G B             a light travelling along D
//   point   PX PY PZ  R G B  [C L Q]         a light at P, attenuated by C + L d + Q d^2
//   texture NAME N (stretch | tile T)        an N x N checker of two shades over a colour ramp
//   material NAME  DR DG DB  SR SG SB  POWER [texture NAME]
//   mesh    NAME sphere SLICES STACKS (smooth | faceted)
//   mesh    NAME cylinder SLICES (smooth | faceted)
//   mesh    NAME box (smooth | faceted)
//   mesh    NAME plane                       the square [-1, 1]^2 at y = 0, facing +y
//   component NAME                           parts until `end`:
//     part MESH MATERIAL [scale X Y Z] [rotate AX AY AZ DEGREES] [translate X Y Z]
//     use  COMPONENT     [scale X Y Z] [rotate AX AY AZ DEGREES] [translate X Y Z]
//   end
//   draw COMPONENT                           the root: once, after its component
//
// Names are defined once, before they are used (so components cannot contain themselves).
// Every mistake is a cg::InputError naming the file and the line.
#pragma once
#include "cg/camera.h"
#include "scene_graph.h"

#include <string>
#include <vector>

namespace scene3d {

// A mesh in its own coordinates: positions, texture coordinates (one per position) and
// triangles, counter-clockwise seen from outside. Smooth meshes share a vertex among the faces
// around it; faceted ones give every face its own vertices (§6.3.2).
struct Mesh {
    std::string name;
    std::vector<glm::dvec3> positions;
    std::vector<glm::dvec2> uvs;
    std::vector<glm::ivec3> triangles;
};

struct Scene {
    cg::Camera camera;
    Lighting lighting;
    std::vector<Texture> textures;
    std::vector<Material> materials;
    std::vector<Mesh> meshes;
    SceneGraph graph;
};

// The limits a scene file is held to (beyond them: an error naming the line).
constexpr int kMaxSlices = 512;        // sphere and cylinder slices (at least 3)
constexpr int kMaxStacks = 256;        // sphere stacks (at least 2)
constexpr int kMaxTextureSize = 256;   // texture N
constexpr long kMaxInstances = 100000; // meshes the root draws, counting every reuse

Scene readScene(const std::string& path);

// The meshes, unit-sized about the origin: a sphere of radius 1 (slices around y, stacks from
// pole to pole, u around and v up), a cylinder of radius 1 from y = -1 to 1 with its caps, the
// cube [-1, 1]^3 and the square [-1, 1]^2 at y = 0 (u along x, v along -z).
Mesh sphereMesh(int slices, int stacks, bool smooth);
Mesh cylinderMesh(int slices, bool smooth);
Mesh boxMesh(bool smooth);
Mesh planeMesh();

// How many meshes the component draws, counting every reuse (saturating at kMaxInstances + 1).
long instanceCount(const SceneGraph& graph, int component);

} // namespace scene3d
