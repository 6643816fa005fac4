// Lab 06-scene-graph-3d (given): the picture of a scene through your functions. Which triangle
// each pixel sees comes from the framework (cg::meshHits: one ray per pixel through Embree);
// everything that decides the colour is yours: the world matrices (06.1, 06.2), the normals
// (06.3, 06.4), the reflectance model (06.5), the shading (06.6) and the texture (06.7).
#pragma once
#include "cg/image.h"
#include "cg/mesh.h"
#include "scene_file.h"

#include <functional>

namespace scene3d {

constexpr Colour kBackground{0.06, 0.07, 0.10};

// The whole scene as one mesh in world coordinates: every instance's positions through its
// world matrix, its normals (your vertexNormals, once per mesh) through your normalMatrix and
// transformNormal, and what each triangle is made of.
struct WorldMesh {
    cg::TriMesh mesh;
    std::vector<glm::dvec3> normals; // per position, unit or zero
    std::vector<glm::dvec2> uvs;     // per position
    std::vector<int> material;       // per triangle
};
WorldMesh worldMesh(const Scene& scene, const std::vector<Instance>& instances);

struct RenderOptions {
    int width = 160, height = 120;
    Shading shading = Shading::Phong;
};

// The picture: flatten (06.2), worldMesh, then per pixel your shade (06.6) with the texture's
// texel (06.7) in the diffuse colour; colours clamped to [0, 1]. Linear RGB.
cg::Image render(const Scene& scene, const RenderOptions& options);
// The same from a world mesh already made (the study times the parts apart).
cg::Image render(const Scene& scene, const WorldMesh& world, const RenderOptions& options);

// The study (--study): a sphere tessellated more and more finely, its silhouette against the
// exact sphere's, and the time of a picture; writes study.csv and study.png into `out`.
void runStudy(const std::string& out, bool quiet);

} // namespace scene3d
