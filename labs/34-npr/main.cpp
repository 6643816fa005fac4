// Lab 34-npr driver (given): draws a mesh as lines with your functions: its contours and
// boundaries (black), its ridges (dark red) and valleys (blue), each chained and stroked with a
// taper, hidden edges left out; beside it the mesh shaded, for comparison. With --study it
// measures how stable the contour of a torus is as its mesh is refined, against the time.
//
// clang-format off
//   tools/labs run 34-npr                                  out/34-npr/lines.png, lines.svg, mesh.png
//   tools/labs run 34-npr -- --azimuth 60 --elevation 10   another view
//   tools/labs run 34-npr -- --crease 20 --taper 0         more lines, strokes of even width
//   tools/labs run 34-npr -- --scene my.obj                your own mesh (an OBJ file)
//   tools/labs run 34-npr -- --study                       also study.csv and study.png
//   tools/labs run 34-npr -- --window                      orbit the mesh with sliders
// clang-format on
#include "cg/cli.h"
#include "cg/error.h"
#include "cg/explorer.h"
#include "cg/image.h"
#include "cg/plot.h"
#include "cg/progress.h"
#include "cg/task_survey.h"
#include "cg/timing.h"
#include "drawing.h"
#include "npr.h"
#include "surfaces.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <optional>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace npr;

namespace {

cg::TaskSurvey surveyNprTasks() {
    static const cg::TriMesh m = foldedSheet(30);
    static const Edge e{1, 4, 0, 2};
    // clang-format off
    return cg::TaskSurvey("34-npr", {
        {"34.1", "face normals", [] { faceNormal(m, 0); }},
        {"34.1", "the edge list", [] { meshEdges(m); }},
        {"34.2", "front faces", [] { frontFacing(m, 0, View{}); }},
        {"34.2", "contours", [] { contourEdges(m, {e}, View{}); }},
        {"34.3", "dihedral angles", [] { dihedralAngle(m, e); }},
        {"34.3", "creases", [] { creaseEdges(m, {e}, 0.5); }},
        {"34.4", "signed dihedral angles", [] { signedDihedralAngle(m, e); }},
        {"34.4", "ridges and valleys", [] { ridgesAndValleys(m, {e}, 0.5); }},
        {"34.5", "chains", [] { chainEdges({e}); }},
        {"34.5", "the stroke's width", [] { strokeWidth(0.5, 1, 1, 0.2); }},
        {"34.5", "the stroke's outline", [] { strokeOutline({{0, 0}, {1, 0}}, 1, 0.2); }},
    });
    // clang-format on
}

// The contour as points: each edge's ends and midpoint.
std::vector<glm::dvec3> contourPoints(const cg::TriMesh& m, const Edges& contour) {
    std::vector<glm::dvec3> points;
    for (const Edge& e : contour) {
        const glm::dvec3 a = m.positions[std::size_t(e.v0)], b = m.positions[std::size_t(e.v1)];
        points.insert(points.end(), {a, 0.5 * (a + b), b});
    }
    return points;
}

// The Hausdorff distance between two point sets: the farthest any point of one is from the
// other set, both ways (by brute force: the sets have a few thousand points).
double hausdorff(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b) {
    if (a.empty() || b.empty()) return a.empty() && b.empty() ? 0.0 : INFINITY;
    auto oneWay = [](const std::vector<glm::dvec3>& from, const std::vector<glm::dvec3>& to) {
        double worst = 0;
        for (const glm::dvec3& p : from) {
            double nearest = INFINITY;
            for (const glm::dvec3& q : to)
                nearest = std::min(nearest, glm::dot(p - q, p - q));
            worst = std::max(worst, nearest);
        }
        return std::sqrt(worst);
    };
    return std::max(oneWay(a, b), oneWay(b, a));
}

// The study: a torus (R = 1, r = 0.4) refined step by step, its contour from one eye each time;
// the Hausdorff distance to the previous resolution's contour and to the finest one, against
// the median time of meshEdges and contourEdges.
void runStudy(const fs::path& out, bool quiet) {
    const View view{true, {2.4, 1.1, 2.0}, {}};
    const std::vector<int> steps = {8, 12, 16, 24, 32, 48, 64, 96};
    const int finest = 160;
    cg::Progress progress("study", long(steps.size()) + 1, quiet);
    const cg::TriMesh fine = torus(1.0, 0.4, 2 * finest, finest);
    const std::vector<glm::dvec3> best = contourPoints(fine, contourEdges(fine, meshEdges(fine), view));
    progress.advance();
    cg::CsvTable csv({"minor_segments", "triangles", "contour_edges", "seconds",
                      "hausdorff_to_previous", "hausdorff_to_finest"});
    std::vector<double> seconds, toPrevious, toFinest, previousSeconds;
    std::vector<glm::dvec3> previous;
    if (!quiet) std::printf("%8s %10s %8s %10s %12s %12s\n", "minor", "triangles", "contour", "ms",
                            "to previous", "to finest");
    for (int n : steps) {
        const cg::TriMesh m = torus(1.0, 0.4, 2 * n, n);
        Edges contour;
        const double s = cg::medianSeconds(5, [&] { contour = contourEdges(m, meshEdges(m), view); });
        const std::vector<glm::dvec3> points = contourPoints(m, contour);
        const double h = hausdorff(points, best);
        const double hp = previous.empty() ? NAN : hausdorff(points, previous);
        csv.addRow({std::to_string(n), std::to_string(m.triangles.size()),
                    std::to_string(contour.size()), cg::CsvTable::number(s),
                    cg::CsvTable::number(hp), cg::CsvTable::number(h)});
        if (!quiet)
            std::printf("%8d %10zu %8zu %10.3g %12.4g %12.4g\n", n, m.triangles.size(),
                        contour.size(), s * 1e3, hp, h);
        seconds.push_back(s);
        toFinest.push_back(h);
        if (!previous.empty()) {
            previousSeconds.push_back(s);
            toPrevious.push_back(hp);
        }
        previous = points;
        progress.advance();
    }
    cg::LogLogPlot plot("A torus's contour as its mesh is refined",
                        "seconds (median of 5): edges and contour",
                        "Hausdorff distance between contours (R = 1)");
    plot.add("to the contour at 160 x 320 segments", seconds, toFinest);
    plot.add("to the previous resolution's contour", previousSeconds, toPrevious);
    plot.setLegendCorner(cg::Corner::TopRight);
    cg::saveStudy(out, csv, {{"study.png", plot}});
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Expressive rendering: contours, creases, ridges and valleys drawn as tapered "
                 "strokes (book chapter 34)",
                 "34-npr");
    cg::CommonFlags flags;
    flags.width = 480;
    flags.scene = std::string(CG_LAB_DATA_DIR) + "/vase.obj";
    cg::addCommonFlags(app, flags,
                       cg::kOut | cg::kScene | cg::kWidth | cg::kStudy | cg::kWindow | cg::kQuiet);
    double azimuth = 25, elevation = 20, creaseDegrees = 35;
    LineStyle style;
    app.add_option("--azimuth", azimuth, "The view's angle about the y axis, degrees")
        ->check(CLI::Range(-360.0, 360.0));
    app.add_option("--elevation", elevation, "The view's angle above the horizon, degrees")
        ->check(CLI::Range(-89.0, 89.0));
    app.add_option("--crease", creaseDegrees, "Ridges and valleys bend more than this, degrees")
        ->check(CLI::Range(0.0, 180.0));
    app.add_option("--taper", style.taper, "The share of a stroke's length over which each end narrows")
        ->check(CLI::Range(0.0, 0.5));
    app.add_option("--stroke-width", style.contourWidthMm, "The contours' width, mm on a 60 mm canvas")
        ->check(CLI::Range(0.05, 5.0));
    bool showHidden = false;
    app.add_flag("--show-hidden", showHidden, "Draw the lines the eye does not see too");

    return cg::runMain(app, argc, argv, [&] {
        // CLI11's ranges let NaN through.
        for (auto [name, value] : {std::pair{"--azimuth", azimuth}, {"--elevation", elevation},
                                   {"--crease", creaseDegrees}, {"--taper", style.taper},
                                   {"--stroke-width", style.contourWidthMm}})
            if (!std::isfinite(value))
                throw cg::InputError(std::string(name) + " " + std::to_string(value) +
                                     ": must be a finite number");
        style.featureWidthMm = style.contourWidthMm / 2;
        style.hiddenRemoved = !showHidden;
        const cg::TriMesh mesh = readMesh(flags.scene);
        cg::TaskSurvey tasks = surveyNprTasks(); // after the input is checked
        const float pixelsPerMm = float(flags.width) / style.canvasMm;
        const fs::path out(flags.out);

        // Made first, written after: nothing is half written.
        const cg::Camera camera = orbitCamera(mesh, azimuth, elevation);
        std::vector<std::pair<std::string, cg::Image>> pictures;
        cg::MeshPicture shaded;
        shaded.width = shaded.height = flags.width;
        shaded.edges = false;
        pictures.push_back({"mesh.png", cg::renderMesh(mesh, camera, shaded)});
        std::optional<cg::Canvas> drawing;
        Edges edges;
        tasks.attempt("lines.png", [&] {
            edges = meshEdges(mesh);
            drawing = drawLines(mesh, camera,
                                extractLines(mesh, edges, viewOf(camera), glm::radians(creaseDegrees)),
                                style);
            pictures.push_back({"lines.png", drawing->render(pixelsPerMm)});
        });
        // The window: the view orbits with sliders; when it closes, its last picture is
        // lines_live.png.
        const std::vector<std::string> windowNeeds = {"34.1", "34.2", "34.3", "34.4", "34.5"};
        if (flags.window && tasks.written(windowNeeds)) {
            float az = float(azimuth), el = float(elevation), crease = float(creaseDegrees);
            cg::Image live;
            cg::runExplorer(
                "34-npr: contours (black), ridges (red) and valleys (blue)",
                [&] {
                    const cg::Camera c = orbitCamera(mesh, az, el);
                    live = drawLines(mesh, c,
                                     extractLines(mesh, edges, viewOf(c), glm::radians(double(crease))),
                                     style)
                               .render(pixelsPerMm);
                    return live;
                },
                [&] {
                    bool changed = false;
                    ImGui::SetNextItemWidth(180);
                    changed |= ImGui::SliderFloat("azimuth", &az, -180.0f, 180.0f, "%.0f deg");
                    ImGui::SetNextItemWidth(180);
                    changed |= ImGui::SliderFloat("elevation", &el, -85.0f, 85.0f, "%.0f deg");
                    ImGui::SetNextItemWidth(180);
                    changed |= ImGui::SliderFloat("crease", &crease, 0.0f, 90.0f, "%.0f deg");
                    return changed;
                });
            std::printf("the window closed at azimuth %.0f, elevation %.0f, crease %.0f degrees: "
                        "lines_live.png shows it\n",
                        double(az), double(el), double(crease));
            pictures.push_back({"lines_live.png", live});
        } else if (flags.window) {
            tasks.skip("the window", windowNeeds);
        }

        fs::create_directories(out);
        for (const auto& [name, image] : pictures) {
            cg::saveImage(image, (out / name).string());
            if (!flags.quiet) std::printf("wrote %s\n", (out / name).c_str());
        }
        if (drawing) {
            drawing->saveSvg((out / "lines.svg").string());
            if (!flags.quiet) std::printf("wrote %s\n", (out / "lines.svg").c_str());
        }

        tasks.attempt("the line counts", [&] {
            const Edges all = meshEdges(mesh);
            const LineSet lines =
                extractLines(mesh, all, viewOf(camera), glm::radians(creaseDegrees));
            const auto open = std::count_if(all.begin(), all.end(),
                                            [](const Edge& e) { return e.face1 < 0; });
            std::printf("%zu triangles, %zu edges (%ld on a boundary); from this view %zu on the "
                        "contour, %zu ridges and %zu valleys past %g degrees\n",
                        mesh.triangles.size(), all.size(), long(open), lines.contours.size(),
                        lines.ridges.size(), lines.valleys.size(), creaseDegrees);
        });
        if (flags.study)
            tasks.attempt("study.csv and study.png", [&] { runStudy(out, flags.quiet); });
        tasks.finish();
    });
}
