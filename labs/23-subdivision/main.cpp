// Lab 23-subdivision driver (given): reads a control mesh (mesh_file.h), draws it, refines it
// with your Catmull-Clark step and draws the result and its limit surface; draws a field of
// Bézier patches; with --study, measures level against the distance to the limit surface,
// triangle count and time.
//
// clang-format off
//   tools/labs run 23-subdivision                      out/23-subdivision/*.png: five pictures
//   tools/labs run 23-subdivision -- --levels 3        three steps instead of two
//   tools/labs run 23-subdivision -- --window --width 480   a window with a level slider
//   tools/labs run 23-subdivision -- --mesh labs/23-subdivision/data/creased.obj
//   tools/labs run 23-subdivision -- --study           also study.csv, study.png, study_triangles.png
// clang-format on
#include "cg/cli.h"
#include "cg/error.h"
#include "cg/gl_live.h"
#include "cg/plot.h"
#include "cg/task_survey.h"
#include "cg/timing.h"
#include "mesh_file.h"
#include "pictures.h"
#include "subdivision.h"

#include <glm/geometric.hpp>
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace subdiv;

namespace {

constexpr int kMaxLevels = 12; // --levels: the face budget (kMaxFaces) refuses well before this
constexpr int kStudyLevels = 6;
constexpr int kWindowLevels = 6; // the window's slider; past the budget it stops earlier

// Calls each task once on a trivial input, so a run lists every unwritten task; the driver then
// draws what the written tasks allow and names the rest.
cg::TaskSurvey surveySubdivisionTasks() {
    static const ControlMesh quad = {
        {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2, 3}}, {}};
    // clang-format off
    return cg::TaskSurvey("23-subdivision", {
        {"23.1", "a Bezier patch's point", [] { bezierPatchPoint(BezierPatch{}, 0.5, 0.5); }},
        {"23.2", "the edge table", [] { buildEdges(quad); }},
        {"23.3", "face points", [] { facePoints(quad); }},
        {"23.4", "edge points", [] { edgePoints(quad, EdgeTable{}, {}); }},
        {"23.5", "vertex points", [] { vertexPoints(ControlMesh{}, EdgeTable{}, {}); }},
        {"23.6", "one step", [] { refine(ControlMesh{}); }},
        {"23.6", "several steps", [] { refineUniform(quad, 0); }},
        {"23.7", "limit positions", [] { limitPositions(ControlMesh{}); }},
    });
    // clang-format on
}

// The largest distance of a vertex of `mesh` from its own limit position, relative to the size
// of the mesh's bounding box: how far this level still is from the limit surface, at its
// vertices.
double distanceToLimit(const ControlMesh& mesh) {
    const std::vector<Point> limit = limitPositions(mesh);
    Point lo(1e300), hi(-1e300);
    double worst = 0;
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        lo = glm::min(lo, mesh.positions[v]);
        hi = glm::max(hi, mesh.positions[v]);
        worst = std::max(worst, glm::distance(mesh.positions[v], limit[v]));
    }
    return worst / std::max(glm::distance(lo, hi), 1e-300);
}

std::size_t triangleCount(const ControlMesh& mesh) {
    std::size_t n = 0;
    for (const auto& face : mesh.faces)
        n += face.size() - 2;
    return n;
}

void runStudy(const ControlMesh& control, const std::string& name, const fs::path& out,
              bool quiet) {
    cg::CsvTable csv({"level", "faces", "triangles", "seconds", "distance_to_limit"});
    std::vector<double> seconds, distance, triangles;
    if (!quiet)
        std::printf("\n%5s %9s %10s %12s %18s\n", "level", "faces", "triangles", "ms (median)",
                    "distance to limit");
    for (int level = 1; level <= kStudyLevels; ++level) {
        if (refinedFaceCount(control, level) > kMaxFaces) break;
        ControlMesh fine;
        const double s = cg::medianSeconds(5, [&] { fine = refineUniform(control, level); });
        const double d = distanceToLimit(fine);
        csv.addRow({std::to_string(level), std::to_string(fine.faces.size()),
                    std::to_string(triangleCount(fine)), cg::CsvTable::number(s),
                    cg::CsvTable::number(d)});
        seconds.push_back(s);
        distance.push_back(d);
        triangles.push_back(double(triangleCount(fine)));
        if (!quiet)
            std::printf("%5d %9zu %10zu %12.3g %18.3g\n", level, fine.faces.size(),
                        triangleCount(fine), s * 1e3, d);
    }
    cg::LogLogPlot plot("Catmull-Clark levels 1-" + std::to_string(seconds.size()) + " of " + name,
                        "seconds to refine (median of 5 runs)",
                        "largest vertex distance to the limit / box diagonal");
    plot.add("levels 1, 2, ... (left to right)", seconds, distance);
    plot.setLegendCorner(cg::Corner::TopRight);
    cg::LogLogPlot size("The same levels: distance to the limit against the triangles drawn",
                        "triangles", "largest vertex distance to the limit / box diagonal");
    size.add("levels 1, 2, ... (left to right)", triangles, distance);
    size.setLegendCorner(cg::Corner::TopRight);
    cg::saveStudy(out, csv, {{"study.png", plot}, {"study_triangles.png", size}});
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Bezier patches and Catmull-Clark subdivision surfaces (book chapter 23)",
                 "23-subdivision");
    cg::CommonFlags flags;
    flags.width = kPictureSize;
    cg::addCommonFlags(app, flags, cg::kOut | cg::kWidth | cg::kWindow | cg::kStudy | cg::kQuiet);
    std::string meshFile = std::string(CG_LAB_DATA_DIR) + "/tower.obj";
    int levels = 2;
    app.add_option("--mesh", meshFile, "Control mesh: v, f and crease lines (mesh_file.h)");
    app.add_option("--levels", levels, "Catmull-Clark steps for refined.png and limit.png")
        ->check(CLI::Range(0, kMaxLevels));

    return cg::runMain(app, argc, argv, [&] {
        cg::TaskSurvey tasks = surveySubdivisionTasks();
        const ControlMesh control = readControlMesh(meshFile);
        // Refused before anything is drawn: a level past the face budget is bad input.
        const std::size_t faces = refinedFaceCount(control, levels);
        if (faces > kMaxFaces)
            throw cg::InputError("--levels " + std::to_string(levels) + ": " + meshFile +
                                 " would have " + std::to_string(faces) +
                                 " faces, more than the budget of " + std::to_string(kMaxFaces));

        struct Picture {
            std::string name;
            std::function<cg::Image()> make;
            std::optional<cg::Image> image;
        };
        std::vector<Picture> pictures = {
            {"control.png", [&] { return meshPicture(toTriMesh(control), flags.width); }, {}},
            {"patches.png",
             [&] { return meshPicture(tessellatePatches(examplePatches(), 8), 2 * flags.width); },
             {}},
            {"refined.png",
             [&] { return meshPicture(toTriMesh(refineUniform(control, levels)), flags.width); },
             {}},
            {"levels.png",
             [&] {
                 std::vector<cg::Image> panels;
                 for (int k = 0; k <= 3; ++k)
                     panels.push_back(
                         meshPicture(toTriMesh(refineUniform(control, k)), flags.width));
                 return cg::sideBySide(panels, 0); // pictures left to right, touching
             },
             {}},
            {"limit.png",
             [&] {
                 return meshPicture(toTriMesh(limitMesh(control, std::max(levels, 1))),
                                    flags.width);
             },
             {}},
        };
        for (Picture& p : pictures)
            tasks.attempt(p.name, [&] { p.image = p.make(); });
        // The window: the refined mesh (refined.png at first), a level slider and, once Task 23.7
        // is written, the limit positions.
        if (flags.window && pictures[2].image) {
            const bool canLimit = bool(pictures[4].image);
            int shown = levels, most = 0;
            while (most < kWindowLevels && refinedFaceCount(control, most + 1) <= kMaxFaces)
                ++most;
            shown = std::min(shown, std::max(most, levels));
            bool limit = false;
            std::map<std::pair<int, bool>, cg::Image> seen = {
                {{levels, false}, *pictures[2].image}};
            cg::gl::runLiveWindow(
                "23-subdivision: Catmull-Clark levels", flags.width, flags.width, [&] {
                    cg::gl::LiveLab lab;
                    lab.draw = [&](const cg::gl::RenderTarget& target, const cg::gl::LiveInput&) {
                        auto it = seen.find({shown, limit});
                        if (it == seen.end()) {
                            const ControlMesh m = limit ? limitMesh(control, std::max(shown, 1))
                                                        : refineUniform(control, shown);
                            it = seen.emplace(std::make_pair(shown, limit),
                                              meshPicture(toTriMesh(m), flags.width))
                                     .first;
                        }
                        cg::gl::showImage(it->second, target);
                    };
                    lab.controls = [&] {
                        ImGui::SliderInt("level", &shown, 0, std::max(most, levels));
                        if (canLimit) ImGui::Checkbox("limit positions", &limit);
                    };
                    lab.status = [&] {
                        return std::to_string(refinedFaceCount(control, shown)) + " faces";
                    };
                    return lab;
                });
        } else if (flags.window) {
            tasks.skip("the window", {"23.2", "23.3", "23.4", "23.5", "23.6"});
        }
        const fs::path out(flags.out);
        fs::create_directories(out);
        for (const Picture& p : pictures) {
            if (!p.image) continue;
            cg::saveImage(*p.image, (out / p.name).string());
            if (!flags.quiet) std::printf("wrote %s\n", (out / p.name).c_str());
        }

        tasks.attempt("the distance to the limit", [&] {
            const ControlMesh fine = refineUniform(control, std::max(levels, 1));
            std::printf("%s: %zu faces after %d steps; its vertices are within %.3g of the box "
                        "diagonal from their limit positions\n",
                        fs::path(meshFile).filename().c_str(), fine.faces.size(),
                        std::max(levels, 1), distanceToLimit(fine));
        });
        if (flags.study)
            tasks.attempt("study.csv, study.png and study_triangles.png", [&] {
                runStudy(control, fs::path(meshFile).filename().string(), out, flags.quiet);
            });
        tasks.finish(); // exit code 2 naming what is left, once the pictures are written
    });
}
