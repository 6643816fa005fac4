// The picture of a scene through the student's functions, and the tessellation study (given).
#include "renderer.h"

#include "cg/error.h"
#include "cg/parallel.h"
#include "cg/plot.h"
#include "cg/timing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <numbers>

namespace scene3d {

WorldMesh worldMesh(const Scene& scene, const std::vector<Instance>& instances) {
    WorldMesh w;
    // Each mesh's vertex normals once, in its own coordinates; each instance carries them.
    std::vector<std::vector<glm::dvec3>> objectNormals(scene.meshes.size());
    for (const Instance& inst : instances) {
        if (inst.mesh < 0 || inst.mesh >= int(scene.meshes.size()) || inst.material < 0 ||
            inst.material >= int(scene.materials.size()))
            throw cg::InputError("an instance names mesh " + std::to_string(inst.mesh) +
                                 " and material " + std::to_string(inst.material) +
                                 ", which the scene does not have");
        const Mesh& m = scene.meshes[size_t(inst.mesh)];
        std::vector<glm::dvec3>& normals = objectNormals[size_t(inst.mesh)];
        if (normals.empty()) normals = vertexNormals(m.positions, m.triangles);
        if (normals.size() != m.positions.size())
            throw cg::InputError("vertexNormals gave " + std::to_string(normals.size()) +
                                 " normals for " + std::to_string(m.positions.size()) +
                                 " vertices");
        const glm::dmat3 carry = normalMatrix(inst.world);
        const int first = int(w.mesh.positions.size());
        for (size_t i = 0; i < m.positions.size(); ++i) {
            w.mesh.positions.push_back(glm::dvec3(inst.world * glm::dvec4(m.positions[i], 1.0)));
            w.normals.push_back(transformNormal(carry, normals[i]));
            w.uvs.push_back(m.uvs[i]);
        }
        for (const glm::ivec3& t : m.triangles) {
            w.mesh.triangles.push_back(t + first);
            w.material.push_back(inst.material);
        }
    }
    return w;
}

cg::Image render(const Scene& scene, const WorldMesh& world, const RenderOptions& o) {
    cg::Image image(o.width, o.height, 3);
    if (world.mesh.triangles.empty()) { // nothing to see: the background
        for (int y = 0; y < o.height; ++y)
            for (int x = 0; x < o.width; ++x)
                image.setRgb(x, y, glm::vec3(kBackground));
        return image;
    }
    const std::vector<cg::MeshHit> hits = cg::meshHits(world.mesh, scene.camera, o.width, o.height);
    cg::parallelTiles(o.width, o.height, 16, [&](const cg::Tile& tile) {
        for (int y = tile.y0; y < tile.y1; ++y)
            for (int x = tile.x0; x < tile.x1; ++x) {
                const cg::MeshHit& hit = hits[size_t(y) * size_t(o.width) + size_t(x)];
                Colour c = kBackground;
                if (hit.triangle >= 0) {
                    const glm::ivec3 t = world.mesh.triangles[size_t(hit.triangle)];
                    SurfaceSample s;
                    s.weights = {1.0 - hit.b1 - hit.b2, hit.b1, hit.b2};
                    glm::dvec2 uv(0.0);
                    for (int k = 0; k < 3; ++k) {
                        s.corners[size_t(k)] = {world.mesh.positions[size_t(t[k])],
                                                world.normals[size_t(t[k])]};
                        uv += s.weights[size_t(k)] * world.uvs[size_t(t[k])];
                    }
                    s.material = scene.materials[size_t(world.material[size_t(hit.triangle)])];
                    if (s.material.texture >= 0)
                        s.material.diffuse *= texel(scene.textures[size_t(s.material.texture)], uv);
                    s.eye = scene.camera.position;
                    c = glm::clamp(shade(o.shading, s, scene.lighting), Colour(0.0), Colour(1.0));
                    if (!std::isfinite(c.x + c.y + c.z)) c = Colour(1.0, 0.0, 1.0); // NaN: magenta
                }
                image.setRgb(x, y, glm::vec3(c));
            }
    });
    return image;
}

cg::Image render(const Scene& scene, const RenderOptions& o) {
    if (scene.graph.root < 0) throw cg::InputError("the scene draws nothing (no root)");
    return render(scene, worldMesh(scene, flatten(scene.graph)), o);
}

// ---------------------------------------------------------------- the study

namespace {

// The unit sphere at the origin seen from (0, 0, 4), lit from the upper left.
Scene studyScene(int slices) {
    Scene s;
    s.camera.position = {0.0, 0.0, 4.0};
    s.camera.target = {0.0, 0.0, 0.0};
    s.camera.verticalFovDegrees = 32.0;
    s.camera.zNear = 0.01;
    s.lighting.ambient = Colour(0.1);
    s.lighting.directional.push_back({{1.0, -1.0, -1.0}, Colour(0.9)});
    Material m;
    m.diffuse = {0.7, 0.5, 0.3};
    m.specular = Colour(0.4);
    m.specularPower = 30.0;
    s.materials.push_back(m);
    s.meshes.push_back(sphereMesh(slices, slices / 2, true));
    s.graph.components.push_back({"ball", {Part{{}, 0, 0, -1}}});
    s.graph.root = 0;
    return s;
}

} // namespace

void runStudy(const std::string& out, bool quiet) {
    constexpr int kSize = 256;
    // Past 192 slices fewer than one pixel in the outline is wrong: the measure reads 0.
    const std::vector<int> levels = {6, 8, 12, 16, 24, 32, 48, 64, 96, 128, 192};
    // The exact sphere's silhouette seen from distance 4: a circle of angular radius
    // asin(1 / 4), so of radius tan(asin(1 / 4)) / tan(16 degrees) of half the picture.
    const double radiusPx = std::tan(std::asin(0.25)) / std::tan(glm::radians(16.0)) * 0.5 * kSize;
    cg::CsvTable csv(
        {"slices", "triangles", "silhouette_error_px", "predicted_px", "flat_ms", "phong_ms"});
    std::vector<double> err, predicted, flatMs, phongMs, triangles;
    if (!quiet)
        std::printf("\n%6s %9s %14s %12s %9s %9s\n", "slices", "triangles", "silhouette px",
                    "predicted px", "flat ms", "Phong ms");
    for (int slices : levels) {
        const Scene scene = studyScene(slices);
        // The silhouette error: the pixels the mesh covers and the sphere does not, or the other
        // way, per pixel of the circle's length: the mean distance between the two outlines.
        const WorldMesh world = worldMesh(scene, flatten(scene.graph));
        const std::vector<cg::MeshHit> hits = cg::meshHits(world.mesh, scene.camera, kSize, kSize);
        long wrong = 0;
        for (const cg::MeshHit& h : hits) {
            // The exact sphere: |o + t d|^2 = 1 has a root where b^2 - c >= 0 (d unit).
            const double b = glm::dot(h.origin, h.direction);
            const double c = glm::dot(h.origin, h.origin) - 1.0;
            wrong += (b * b - c >= 0.0) != (h.triangle >= 0);
        }
        const double e = double(wrong) / (2 * std::numbers::pi * radiusPx);
        // The mesh lies inside the sphere; along the silhouette its edges are chords of the
        // circle, each 2 pi / slices of it, whose gap to the arc averages 2/3 of its sag
        // r (1 - cos(pi / slices)).
        const double p = 2.0 / 3.0 * radiusPx * (1.0 - std::cos(std::numbers::pi / slices));
        RenderOptions o;
        o.width = o.height = kSize;
        o.shading = Shading::Flat;
        const double flat = 1e3 * cg::medianSeconds(7, [&] { (void)render(scene, o); });
        o.shading = Shading::Phong;
        const double phong = 1e3 * cg::medianSeconds(7, [&] { (void)render(scene, o); });
        const double tris = double(scene.meshes[0].triangles.size());
        csv.addRow({std::to_string(slices), std::to_string(long(tris)), cg::CsvTable::number(e),
                    cg::CsvTable::number(p), cg::CsvTable::number(flat),
                    cg::CsvTable::number(phong)});
        err.push_back(e);
        predicted.push_back(p);
        flatMs.push_back(flat);
        phongMs.push_back(phong);
        triangles.push_back(tris);
        if (!quiet)
            std::printf("%6d %9ld %14.3g %12.3g %9.3g %9.3g\n", slices, long(tris), e, p, flat,
                        phong);
    }
    cg::LogLogPlot plot("A sphere's silhouette against its tessellation (256 x 256 pixels)",
                        "time per picture (ms, median of 7)",
                        "silhouette error (pixels, mean along the outline)");
    plot.add("Phong shading", phongMs, err);
    plot.add("flat shading", flatMs, err);
    plot.setLegendCorner(cg::Corner::TopRight);
    cg::LogLogPlot tess("Silhouette error against triangles", "triangles in the sphere",
                        "silhouette error (pixels, mean along the outline)");
    tess.add("measured", triangles, err);
    tess.add("predicted: 2/3 of the chords' sag", triangles, predicted, true);
    tess.setLegendCorner(cg::Corner::TopRight);
    const std::filesystem::path dir(out);
    cg::saveStudy(dir, csv, {{"study.png", plot}, {"study_triangles.png", tess}});
}

} // namespace scene3d
