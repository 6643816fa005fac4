// Lab 09-mesh-functions driver (given): draws a hexagon's vertex colours extended over it
// (interpolation.png), triangles filled by scanlines (scanline.png), one square and one grid cut
// along each diagonal (diagonals.png), and a textured box and cylinder whose texture
// coordinates differ across their seams (textured.png, cylinder.png). With --study it measures
// the error and time of each interpolation scheme on finer and finer grids.
//
// clang-format off
//   tools/labs run 09-mesh-functions                       out/09-mesh-functions/*.png
//   tools/labs run 09-mesh-functions -- --mesh my.obj      textured.png of your own OBJ (v, vt, f v/vt)
//   tools/labs run 09-mesh-functions -- --width 512        larger pictures
//   tools/labs run 09-mesh-functions -- --window           the ridge's grid live: cells and diagonal
//   tools/labs run 09-mesh-functions -- --study            also study.csv, study.png
// clang-format on
#include "cg/cli.h"
#include "cg/error.h"
#include "cg/explorer.h"
#include "cg/image.h"
#include "cg/paths.h"
#include "cg/task_survey.h"
#include "mesh_functions.h"
#include "pictures.h"
#include "surfaces.h"

#include <cstdio>
#include <filesystem>
#include <functional>
#include <imgui.h>
#include <optional>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace meshfn;

namespace {

// Calls each task once on a trivial input, so a run lists every unwritten task; the driver then
// makes what the written tasks allow and names the rest.
cg::TaskSurvey surveyMeshFunctionTasks() {
    const PlanarMesh one{{{0, 0}, {1, 0}, {0, 1}}, {{0, 1, 2}}};
    const TexturedMesh tex{
        {glm::dvec3(0), {1, 0, 0}, {0, 1, 0}}, {glm::dvec2(0), {1, 0}, {0, 1}}, {{0, 1, 2}}};
    // clang-format off
    return cg::TaskSurvey("09-mesh-functions", {
        {"09.1", "barycentric weights", [] { barycentricWeights({0.2, 0.2}, {0, 0}, {1, 0}, {0, 1}); }},
        {"09.2", "locating a point", [&] { locate(one, {0.2, 0.2}); }},
        {"09.2", "the piecewise-linear extension", [&] { extend(one, {glm::dvec3(0), glm::dvec3(1), glm::dvec3(2)}, {0.2, 0.2}); }},
        {"09.3", "scanline interpolation", [] { ValueImage v(2, 2); scanlineTriangle(v, {glm::dvec2(0), {2, 0}, {0, 2}}, {glm::dvec3(0), glm::dvec3(1), glm::dvec3(2)}); }},
        {"09.4", "grid triangulations", [] { triangulateGrid(1, Diagonal::Rising, ridge); }},
        {"09.5", "splitting seams", [] { splitSeams(CornerMesh{{glm::dvec3(0), {1, 0, 0}, {0, 1, 0}}, {glm::dvec2(0), {1, 0}, {0, 1}}, {{0, 1, 2}}, {{0, 1, 2}}}); }},
        {"09.6", "texture coordinates", [&] { textureCoordinate(tex, 0, 0.2, 0.3); }},
        {"09.6", "texture lookup", [] { sampleTexture(cg::Image(1, 1), {0.5, 0.5}); }},
    });
    // clang-format on
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Functions on meshes: barycentric and scanline interpolation, triangulations, "
                 "seams, texture mapping (chapter 9)",
                 "09-mesh-functions");
    cg::CommonFlags flags;
    cg::addCommonFlags(app, flags, cg::kOut | cg::kWindow | cg::kStudy | cg::kQuiet);
    std::string meshFile;
    int width = 192;
    app.add_option("--mesh", meshFile,
                   "textured.png's mesh: an OBJ with texture coordinates (f v/vt ...); "
                   "default labs/09-mesh-functions/data/box.obj");
    app.add_option("--width", width, "each picture's width and height, pixels")
        ->check(CLI::Range(32, 2048))
        ->capture_default_str();

    return cg::runMain(app, argc, argv, [&] {
        cg::TaskSurvey tasks = surveyMeshFunctionTasks();
        // Bad input first, before anything runs.
        const CornerMesh box =
            readCornerObj(meshFile.empty() ? std::string(CG_LAB_DATA_DIR) + "/box.obj" : meshFile);
        const int panel = width / 2;

        struct Picture {
            const char* name;
            std::function<cg::Image()> make;
            std::optional<cg::Image> image;
        };
        std::vector<Picture> pictures = {
            {"interpolation.png", [&] { return interpolationPicture(width); }, {}},
            {"scanline.png", [&] { return scanlinePicture(width); }, {}},
            {"diagonals.png", [&] { return diagonalsPicture(panel); }, {}},
            {"textured.png",
             [&] {
                 return texturedPicture(box, width, width, {1.0, 0.8, 1.6});
             },
             {}},
            {"cylinder.png",
             [&] {
                 return texturedPicture(cylinderMesh(16, 4), width, width, {0.35, 0.5, 1.0});
             },
             {}},
        };
        for (Picture& p : pictures) // everything is made before anything is written
            tasks.attempt(p.name, [&] { p.image = p.make(); });
        if (flags.window && pictures[2].image) {
            // The ridge's grid live: the number of cells a side and the diagonal.
            int cells = 5, shown = int(Diagonal::Rising);
            std::optional<cg::Image> grid;
            cg::runExplorer(
                "09-mesh-functions: the ridge on a grid, live",
                [&] {
                    grid = gridPicture(cells, Diagonal(shown), width);
                    return *grid;
                },
                [&] {
                    bool changed = false;
                    for (Diagonal d : {Diagonal::Rising, Diagonal::Falling, Diagonal::Adaptive}) {
                        if (d != Diagonal::Rising) ImGui::SameLine();
                        changed |= ImGui::RadioButton(diagonalName(d), &shown, int(d));
                    }
                    ImGui::SetNextItemWidth(160);
                    changed |= ImGui::SliderInt("cells a side", &cells, 1, 32);
                    return changed;
                });
            pictures.push_back({"grid.png", {}, grid});
            std::printf("the window closed on %d x %d cells, %s: grid.png shows them\n", cells,
                        cells, diagonalName(Diagonal(shown)));
        } else if (flags.window) {
            tasks.skip("the window", {"09.1", "09.4"});
        }
        const fs::path out(flags.out);
        fs::create_directories(out);
        for (const Picture& p : pictures) {
            if (!p.image) continue;
            cg::saveImage(*p.image, (out / p.name).string());
            if (!flags.quiet) std::printf("wrote %s\n", (out / p.name).c_str());
        }
        tasks.attempt("the square's centre by each diagonal", [] {
            const std::vector<double> corners{1, 0, 0, 1};
            for (Diagonal d : {Diagonal::Rising, Diagonal::Falling})
                std::printf("the square with 1 at (0, 0) and (1, 1), 0 at the other corners, cut "
                            "along the %s diagonal: %.3g at its centre\n",
                            diagonalName(d),
                            gridValue(triangulateGrid(1, d, ridge), 1, corners, {0.5, 0.5}));
        });
        if (flags.study)
            tasks.attempt("study.csv and study.png", [&] { runStudy(out, flags.quiet); });
        tasks.finish(); // exit code 2 naming what is left, once the pictures are written
    });
}
