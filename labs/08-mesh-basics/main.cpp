// Lab 08-mesh-basics driver (given): reads a mesh, draws its boundary, lists what is wrong with
// a broken one, collapses and swaps edges with your Tasks 08.6 and 08.7, and draws a polyline's
// boundary; with --study, measures the memory of three mesh structures against the time each
// takes to find the boundary.
//
// clang-format off
//   tools/labs run 08-mesh-basics                     out/08-mesh-basics/*.png: five pictures
//   tools/labs run 08-mesh-basics -- --mesh labs/08-mesh-basics/data/sheet.ply
//   tools/labs run 08-mesh-basics -- --keep 0.25      collapse until a quarter of the triangles are left
//   tools/labs run 08-mesh-basics -- --study          also study.csv, study.png, study_sizes.png
//   tools/labs run 08-mesh-basics -- --window         orbit the mesh, its boundary in red
// clang-format on
#include "cg/cli.h"
#include "cg/error.h"
#include "cg/gl_live.h"
#include "cg/mesh_io.h"
#include "cg/task_survey.h"
#include "mesh_basics.h"
#include "pictures.h"
#include "study.h"

#include <glm/gtc/matrix_transform.hpp>
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace mb;

namespace {

// Calls each task once on a trivial input, so a run lists every unwritten task; the driver then
// draws what the written tasks allow and names the rest.
cg::TaskSurvey surveyMeshTasks() {
    static const TriMesh one = {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}, {}};
    // clang-format off
    return cg::TaskSurvey("08-mesh-basics", {
        {"08.1", "the boundary of a polyline", [] { polylineBoundary(Polyline{}); }},
        {"08.2", "edge uses", [] { edgeUses(one); }},
        {"08.2", "boundary edges", [] { boundaryEdges(one); }},
        {"08.3", "the Euler characteristic", [] { eulerCharacteristic(one); }},
        {"08.3", "boundary loops", [] { boundaryLoops(one); }},
        {"08.4", "the manifold checks", [] { checkMesh(one); }},
        {"08.5", "triangle neighbours", [] { triangleNeighbours(one); }},
        {"08.6", "the edge collapse", [] { TriMesh m = one; collapseEdge(m, 5, 6, {}); }},
        {"08.7", "the edge swap", [] { TriMesh m = one; swapEdge(m, 5, 6); }},
    });
    // clang-format on
}

// The camera turned about the mesh's centre: `turn` degrees about the world's up, then `tilt`
// degrees over (the window's sliders; 0 and 0 is the pictures' camera).
cg::Camera orbit(cg::Camera c, float turn, float tilt) {
    const glm::dvec3 offset = c.position - c.target;
    const glm::dvec3 side = glm::normalize(glm::cross(c.up, offset));
    const glm::dmat4 r = glm::rotate(glm::dmat4(1.0), glm::radians(double(turn)), c.up) *
                         glm::rotate(glm::dmat4(1.0), glm::radians(double(tilt)), side);
    c.position = c.target + glm::dvec3(r * glm::dvec4(offset, 0.0));
    c.up = glm::dvec3(r * glm::dvec4(c.up, 0.0));
    return c;
}

void describe(const std::string& name, const TriMesh& mesh, cg::TaskSurvey& tasks) {
    tasks.attempt("the summary of " + name, [&] {
        const int chi = eulerCharacteristic(mesh);
        const std::size_t edges = edgeUses(mesh).size();
        std::printf("%s: V = %zu, E = %zu, F = %zu, V - E + F = %d\n", name.c_str(),
                    mesh.positions.size(), edges, mesh.triangles.size(), chi);
    });
    tasks.attempt("the checks of " + name, [&] {
        const MeshReport r = checkMesh(mesh);
        std::printf("  %s, %s: %zu non-manifold edges, %zu misoriented edges, %zu non-manifold "
                    "vertices, %zu isolated vertices\n",
                    r.manifold() ? "a manifold" : "not a manifold",
                    r.oriented() ? "oriented" : "not oriented", r.nonmanifoldEdges.size(),
                    r.misorientedEdges.size(), r.nonmanifoldVertices.size(),
                    r.isolatedVertices.size());
        if (!r.manifold()) return; // its loops are not defined
        std::vector<std::vector<int>> loops = boundaryLoops(mesh);
        std::printf("  %zu boundary loops", loops.size());
        for (std::size_t k = 0; k < loops.size(); ++k)
            std::printf("%s%zu", k ? ", " : " of ", loops[k].size());
        std::printf("%s\n", loops.empty() ? "" : " edges");
    });
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Meshes in 2D and 3D: boundaries, manifolds, edge collapse and swap (book "
                 "chapter 8)",
                 "08-mesh-basics");
    cg::CommonFlags flags;
    flags.width = kPictureSize;
    cg::addCommonFlags(app, flags, cg::kOut | cg::kWidth | cg::kWindow | cg::kStudy | cg::kQuiet);
    const std::string data = CG_LAB_DATA_DIR;
    std::string meshFile = data + "/sheet.ply", brokenFile = data + "/broken.obj",
                polylineFile = data + "/polyline.obj";
    double keep = 0.5;
    app.add_option("--mesh", meshFile, "The mesh to draw, simplify and swap (.obj or .ply)");
    app.add_option("--checks", brokenFile, "The mesh whose faults checks.png shows (.obj or .ply)");
    app.add_option("--polyline", polylineFile, "An OBJ file with 'l' lines, for polyline.png");
    app.add_option("--keep", keep, "The share of the triangles collapsed.png keeps")
        ->check(CLI::Range(0.01, 1.0));

    return cg::runMain(app, argc, argv, [&] {
        cg::TaskSurvey tasks = surveyMeshTasks();
        // Every file is read and checked before anything is drawn.
        const TriMesh mesh = cg::loadMesh(meshFile);
        const TriMesh broken = cg::loadMesh(brokenFile);
        const Polyline line = polylineFromFile(cg::readMeshFile(polylineFile), polylineFile);
        if (mesh.triangles.empty()) throw cg::InputError(meshFile + ": no faces");
        if (broken.triangles.empty()) throw cg::InputError(brokenFile + ": no faces");

        const int size = flags.width;
        const cg::Camera camera = meshCamera(mesh), brokenCamera = meshCamera(broken);
        std::optional<cg::Canvas> polyline;
        std::vector<std::pair<std::string, cg::Image>> pictures;
        tasks.attempt("polyline.png", [&] { polyline = polylinePicture(line, polylineBoundary(line)); });
        tasks.attempt("boundary.png", [&] {
            pictures.emplace_back("boundary.png",
                                  meshPicture(mesh, camera, boundaryEdges(mesh), size));
        });
        tasks.attempt("checks.png", [&] {
            const MeshReport r = checkMesh(broken);
            std::vector<glm::ivec2> faults = r.nonmanifoldEdges;
            faults.insert(faults.end(), r.misorientedEdges.begin(), r.misorientedEdges.end());
            pictures.emplace_back("checks.png", meshPicture(broken, brokenCamera, faults, size));
        });
        tasks.attempt("collapsed.png", [&] {
            TriMesh simple = mesh;
            const int n = simplify(simple, keep, flags.quiet);
            if (!flags.quiet)
                std::printf("collapsed %d edges: %zu triangles of %zu left\n", n,
                            simple.triangles.size(), mesh.triangles.size());
            pictures.emplace_back("collapsed.png",
                                  sideBySide({meshPicture(mesh, camera, {}, size),
                                              meshPicture(simple, camera, {}, size)}));
        });
        tasks.attempt("swapped.png", [&] {
            TriMesh swapped = mesh;
            const int n = swapToShorter(swapped);
            if (!flags.quiet) std::printf("swapped %d edges for shorter ones\n", n);
            pictures.emplace_back("swapped.png",
                                  sideBySide({meshPicture(mesh, camera, {}, size),
                                              meshPicture(swapped, camera, {}, size)}));
        });

        const fs::path out(flags.out);
        fs::create_directories(out);
        if (polyline) {
            polyline->savePng((out / "polyline.png").string(), 4.0f);
            if (!flags.quiet) std::printf("wrote %s\n", (out / "polyline.png").c_str());
        }
        for (const auto& [name, image] : pictures) {
            cg::saveImage(image, (out / name).string());
            if (!flags.quiet) std::printf("wrote %s\n", (out / name).c_str());
        }
        // The window: the mesh with its boundary (boundary.png at first), turned and tilted by two
        // sliders, each frame drawn again through the framework's mesh picture.
        const bool haveBoundary = std::any_of(pictures.begin(), pictures.end(),
                                              [](const auto& p) { return p.first == "boundary.png"; });
        if (flags.window && haveBoundary) {
            const std::vector<glm::ivec2> boundary = boundaryEdges(mesh);
            float turn = 0.0f, tilt = 0.0f; // degrees
            cg::gl::runLiveWindow("08-mesh-basics: orbit the mesh", size, size, [&] {
                cg::gl::LiveLab lab;
                lab.draw = [&](const cg::gl::RenderTarget& target, const cg::gl::LiveInput&) {
                    cg::gl::showImage(meshPicture(mesh, orbit(camera, turn, tilt), boundary, size),
                                      target);
                };
                lab.controls = [&] {
                    ImGui::SliderFloat("turn", &turn, -180.0f, 180.0f, "%.0f deg");
                    ImGui::SliderFloat("tilt", &tilt, -80.0f, 80.0f, "%.0f deg");
                };
                lab.status = [&] {
                    return std::to_string(mesh.triangles.size()) + " triangles, " +
                           std::to_string(boundary.size()) + " boundary edges";
                };
                return lab;
            });
        } else if (flags.window) {
            tasks.skip("the window", {"08.2"});
        }
        describe(fs::path(meshFile).filename().string(), mesh, tasks);
        describe(fs::path(brokenFile).filename().string(), broken, tasks);
        if (flags.study)
            tasks.attempt("study.csv, study.png and study_sizes.png",
                          [&] { runStudy(out, flags.quiet); });
        tasks.finish(); // exit code 2 naming what is left, once the pictures are written
    });
}
