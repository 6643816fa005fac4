// Lab 06-scene-graph-3d driver (given): reads a scene file (scene_file.h says the format),
// walks its scene graph with your functions and draws it three ways: flat, Gouraud and Phong
// shading, plus a picture of the bare meshes as soon as the graph can be walked. With --window
// it shows one of the shaded pictures; with --study it measures a sphere's silhouette against
// its tessellation.
//
// clang-format off
//   tools/labs run 06-scene-graph-3d                    out/06-scene-graph-3d/*.png
//   tools/labs run 06-scene-graph-3d -- --scene labs/06-scene-graph-3d/data/shapes.scene
//   tools/labs run 06-scene-graph-3d -- --window --shading gouraud
//   tools/labs run 06-scene-graph-3d -- --study         also study.csv, study.png, study_triangles.png
// clang-format on
#include "cg/cli.h"
#include "cg/error.h"
#include "cg/image.h"
#include "cg/mesh.h"
#include "cg/parallel.h"
#include "cg/task_survey.h"
#include "cg/viewer.h"
#include "renderer.h"
#include "scene_file.h"
#include "scene_graph.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <glm/geometric.hpp>
#include <string>

namespace fs = std::filesystem;
using namespace scene3d;

namespace {

// Calls each task once on a trivial input, so a run lists every unwritten task.
cg::TaskSurvey surveyTasks() {
    // clang-format off
    return cg::TaskSurvey("06-scene-graph-3d", {
        {"06.1", "a part's matrix", [] { localMatrix({}); }},
        {"06.2", "flattening the graph", [] {
            SceneGraph g;
            g.components.push_back({"one", {Part{{}, 0, 0, -1}}});
            g.root = 0;
            flatten(g);
        }},
        {"06.3", "the normal matrix", [] { normalMatrix(glm::dmat4(1.0)); }},
        {"06.3", "carrying a normal", [] { transformNormal(glm::dmat3(1.0), {0, 0, 1}); }},
        {"06.4", "a face normal", [] { faceNormal({0, 0, 0}, {1, 0, 0}, {0, 1, 0}); }},
        {"06.4", "vertex normals", [] { vertexNormals({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}); }},
        {"06.5", "the reflectance model", [] { reflectance({}, {}, {0, 0, 0}, {0, 0, 1}, {0, 0, 1}); }},
        {"06.6", "shading a pixel", [] {
            SurfaceSample s{{{{{0, 0, 0}, {0, 0, 1}}, {{1, 0, 0}, {0, 0, 1}}, {{0, 1, 0}, {0, 0, 1}}}},
                            {1.0 / 3, 1.0 / 3, 1.0 / 3}, {}, {0, 0, 1}};
            shade(Shading::Gouraud, s, {});
        }},
        {"06.7", "a texel", [] {
            Texture t;
            t.width = t.height = 1;
            t.texels = {Colour(1.0)};
            texel(t, {0.5, 0.5});
        }},
    });
    // clang-format on
}

// The bare meshes where the graph puts them (the framework's flat picture, edges drawn): what
// Tasks 06.1 and 06.2 alone make.
cg::Image structurePicture(const Scene& scene, int width, int height) {
    cg::TriMesh all;
    for (const Instance& inst : flatten(scene.graph)) {
        const Mesh& m = scene.meshes[size_t(inst.mesh)];
        const int first = int(all.positions.size());
        for (const glm::dvec3& p : m.positions)
            all.positions.push_back(glm::dvec3(inst.world * glm::dvec4(p, 1.0)));
        for (const glm::ivec3& t : m.triangles)
            all.triangles.push_back(t + first);
    }
    cg::MeshPicture style;
    style.width = width;
    style.height = height;
    style.background = glm::vec3(kBackground);
    return cg::renderMesh(all, scene.camera, style);
}

const char* shadingName(Shading s) {
    return s == Shading::Flat ? "flat" : s == Shading::Gouraud ? "gouraud" : "phong";
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("A 3D scene graph with reused components, WPF's reflectance model, flat, "
                 "Gouraud and Phong shading (book chapter 6)",
                 "06-scene-graph-3d");
    cg::CommonFlags flags;
    flags.scene = std::string(CG_LAB_DATA_DIR) + "/camel.scene";
    flags.width = 320;
    flags.height = 240;
    cg::addCommonFlags(app, flags,
                       cg::kOut | cg::kScene | cg::kWidth | cg::kHeight | cg::kThreads |
                           cg::kWindow | cg::kStudy | cg::kQuiet);
    std::string shown = "phong";
    app.add_option("--shading", shown, "The shading the window shows")
        ->check(CLI::IsMember({"flat", "gouraud", "phong"}));

    return cg::runMain(app, argc, argv, [&] {
        const Scene scene = readScene(flags.scene); // bad input first, and alone
        cg::ThreadLimit threads(flags.threads);
        cg::TaskSurvey tasks = surveyTasks();
        const fs::path out(flags.out);
        fs::create_directories(out);
        auto save = [&](const cg::Image& image, const std::string& name) {
            cg::saveImage(image, (out / name).string());
            if (!flags.quiet) std::printf("wrote %s\n", (out / name).c_str());
        };

        tasks.attempt("structure.png", [&] {
            save(structurePicture(scene, flags.width, flags.height), "structure.png");
        });
        tasks.attempt("the instance count", [&] {
            const std::vector<Instance> all = flatten(scene.graph);
            if (!flags.quiet)
                std::printf("%s draws %zu meshes\n", fs::path(flags.scene).filename().c_str(),
                            all.size());
        });
        const Shading window = shown == "flat"      ? Shading::Flat
                               : shown == "gouraud" ? Shading::Gouraud
                                                    : Shading::Phong;
        for (Shading s : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
            const std::string name = std::string(shadingName(s)) + ".png";
            const bool drawn = tasks.attempt(name, [&] {
                RenderOptions o;
                o.width = flags.width;
                o.height = flags.height;
                o.shading = s;
                const cg::Image image = render(scene, o);
                save(image, name);
                if (flags.window && s == window)
                    cg::showWhileRendering("06-scene-graph-3d: " + std::string(shadingName(s)) +
                                               " shading",
                                           o.width, o.height, [&](cg::ViewerSink& sink) {
                                               sink.setTileCount(1);
                                               sink.tileDone(image, {0, 0, o.width, o.height});
                                           });
            });
            if (!drawn && flags.window && s == window)
                tasks.skip("the window", {"06.1", "06.2", "06.3", "06.4", "06.5", "06.6"});
        }
        if (flags.study)
            tasks.attempt("study.csv, study.png and study_triangles.png",
                          [&] { runStudy(out.string(), flags.quiet); });
        tasks.finish(); // exit code 2 naming what is left, once the pictures are written
    });
}
