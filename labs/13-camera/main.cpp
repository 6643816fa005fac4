// Lab 13-camera driver (given): reads a scene (a wireframe and named views), draws every view
// through your camera matrices, plots perspective depth against distance, and with --study
// measures how finely a depth buffer can tell two distances apart as near/far varies.
//
//   tools/labs run 13-camera                     out/13-camera/<view>.png and .svg, depth.png
//   tools/labs run 13-camera -- --view corner    one view only
//   tools/labs run 13-camera -- --study          also study.csv and study.png
#include "camera_matrices.h"
#include "cg/cli.h"
#include "cg/plot.h"
#include "cg/task_survey.h"
#include "depth_plot.h"
#include "scene.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace camera;

namespace {

// Paper resolution: the picture is width x height pixels at this many pixels per millimetre.
constexpr float kPixelsPerMm = 4.0f;

// Calls each task once on a trivial input, so a run lists every unwritten task; the driver then
// draws what the written tasks allow and names the rest.
cg::TaskSurvey surveyCameraTasks() {
    // clang-format off
    return cg::TaskSurvey("13-camera", {
        {"13.1", "world to camera", [] { worldToCamera({0, 0, 1}, {0, 0, 0}, {0, 1, 0}); }},
        {"13.2", "perspective matrix", [] { perspective(60, 1, 0.1, 10); }},
        {"13.3", "orthographic matrix", [] { orthographic(-1, 1, -1, 1, 0.1, 10); }},
        {"13.4", "horizontal field of view", [] { horizontalFov(60, 1); }},
        {"13.4", "vertical field of view", [] { verticalFov(60, 1); }},
        {"13.4", "view window size", [] { viewWindowSize(60, 1, 1); }},
        {"13.5", "perspective z", [] { ndcDepth(1, 0.1, 10); }},
        {"13.5", "perspective z inverted", [] { distanceFromNdcDepth(0, 0.1, 10); }},
        {"13.6", "a view specification to one matrix", [] { worldToClip(ViewSpec{}, 1); }},
    });
    // clang-format on
}

// ---------------------------------------------------------------- the study

// Window depth in [0, 1] of a point at distance d, and back, in long double: the study measures
// the depth formats, so its own arithmetic must add nothing they would be blamed for.
using LD = long double;
LD windowDepth(LD d, LD n, LD f) {
    return f * (d - n) / ((f - n) * d);
}
LD distanceOfDepth(LD w, LD n, LD f) {
    return f * n / (f - w * (f - n));
}
LD reversedDepth(LD d, LD n, LD f) {
    return n * (f - d) / ((f - n) * d);
} // 1 - windowDepth
LD distanceOfReversed(LD r, LD n, LD f) {
    return f * n / (r * (f - n) + n);
}

// The smallest distance difference the format can see at distance d: the gap between the
// distances of the stored value of d and of its next representable neighbour away from the eye.
double resolvable(const std::string& format, double d, double n, double f) {
    if (format == "fixed24") {
        const LD levels = 16777215; // 2^24 - 1
        const LD k = std::round(windowDepth(d, n, f) * levels);
        const LD k1 = k < levels ? k + 1 : k - 1;
        return double(
            std::fabs(distanceOfDepth(k1 / levels, n, f) - distanceOfDepth(k / levels, n, f)));
    }
    if (format == "float32") {
        const float s = float(windowDepth(d, n, f));
        const float s1 = s < 1 ? std::nextafter(s, 2.0f) : std::nextafter(s, 0.0f);
        return double(std::fabs(distanceOfDepth(s1, n, f) - distanceOfDepth(s, n, f)));
    }
    // reversed-z float32: stores 1 - depth, which has floating point's fine steps near 0 (far)
    const float s = float(reversedDepth(d, n, f));
    const float s1 = s > 0 ? std::nextafter(s, 0.0f) : std::nextafter(s, 1.0f);
    return double(std::fabs(distanceOfReversed(s1, n, f) - distanceOfReversed(s, n, f)));
}

void runStudy(const fs::path& out) {
    const double far = 1000; // metres
    const std::vector<double> distances = {20, 100, 900};
    const std::vector<std::string> formats = {"fixed24", "float32", "reversed_float32"};
    std::vector<double> ratios, nears;
    for (int k = 0; k <= 12; ++k) { // near from 10 m to 1e-4 m: far/near from 1e2 to 1e7
        const double near = 10 * std::pow(10.0, -k / 2.4);
        nears.push_back(near);
        ratios.push_back(far / near);
    }
    cg::CsvTable csv({"format", "near_m", "far_m", "far_over_near", "distance_m", "resolvable_m",
                      "resolvable_over_distance"});
    cg::LogLogPlot plot("Smallest depth difference a depth buffer resolves (far = 1000 m)",
                        "far / near", "resolvable depth difference at the distance (m)");
    const glm::vec3 palette[3] = {
        {0.000f, 0.188f, 0.445f}, {0.701f, 0.109f, 0.000f}, {0.000f, 0.314f, 0.196f}};
    std::printf("\nresolvable depth difference (m), far = %g m:\n%-18s %10s", far, "format",
                "far/near");
    for (double d : distances)
        std::printf("   at %5g m", d);
    std::printf("\n");
    for (size_t fi = 0; fi < formats.size(); ++fi) {
        std::vector<std::vector<double>> y(distances.size());
        for (size_t i = 0; i < nears.size(); ++i) {
            std::printf("%-18s %10.3g", formats[fi].c_str(), ratios[i]);
            for (size_t j = 0; j < distances.size(); ++j) {
                const double r = resolvable(formats[fi], distances[j], nears[i], far);
                y[j].push_back(r);
                std::printf(" %11.3g", r);
                csv.addRow({formats[fi], cg::CsvTable::number(nears[i]), cg::CsvTable::number(far),
                            cg::CsvTable::number(ratios[i]), cg::CsvTable::number(distances[j]),
                            cg::CsvTable::number(r), cg::CsvTable::number(r / distances[j])});
            }
            std::printf("\n");
        }
        for (size_t j = 0; j < distances.size(); ++j) {
            char name[80];
            std::snprintf(name, sizeof name, "%s at %g m", formats[fi].c_str(), distances[j]);
            cg::PlotSeries& s = plot.add(name, ratios, y[j], j == 1);
            s.colour = palette[fi] * (j == 2 ? 0.55f : 1.0f) + (j == 0 ? 0.35f : 0.0f);
        }
    }
    plot.setYDecades({-8, 6}); // room at the top left for the legend
    plot.setLegendCorner(cg::Corner::TopLeft);
    csv.save((out / "study.csv").string());
    plot.savePng((out / "study.png").string(), 900, 600);
    std::printf("wrote %s\nwrote %s\n", (out / "study.csv").c_str(), (out / "study.png").c_str());
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Camera specifications and transformations (book chapter 13)", "13-camera");
    cg::CommonFlags flags;
    flags.scene = std::string(CG_LAB_DATA_DIR) + "/scene.txt";
    flags.width = 640;
    flags.height = 480;
    cg::addCommonFlags(app, flags,
                       cg::kOut | cg::kScene | cg::kWidth | cg::kHeight | cg::kStudy | cg::kQuiet);
    std::string only;
    bool noGrid = false;
    app.add_option("--view", only, "Draw only the view of this name");
    app.add_flag("--no-grid", noGrid, "Plain paper instead of graph paper");

    return cg::runMain(app, argc, argv, [&] {
        cg::TaskSurvey tasks = surveyCameraTasks();
        // Bad input is reported whatever is unwritten; each view is checked as a camera by your
        // Task 13.6 once it is written (until then, drawing a view names it).
        const Scene scene = readSceneFile(flags.scene, tasks.written({"13.6"}));
        std::vector<const NamedView*> views;
        std::string names;
        for (const NamedView& v : scene.views) {
            names += (names.empty() ? "" : ", ") + v.name;
            if (only.empty() || v.name == only) views.push_back(&v);
        }
        if (views.empty())
            throw cg::InputError("--view: no view named '" + only + "' in " + flags.scene +
                                 " (it has " + names + ")");
        // Draw everything before writing anything: bad input leaves no files behind.
        const double aspect = double(flags.width) / flags.height;
        std::vector<std::optional<cg::Canvas>> pictures(views.size());
        for (size_t i = 0; i < views.size(); ++i)
            tasks.attempt(views[i]->name + ".png", [&] {
                cg::Canvas c(flags.width / kPixelsPerMm, flags.height / kPixelsPerMm);
                if (!noGrid) c.grid(5.0f, 2);
                drawView(scene, views[i]->spec, c);
                pictures[i] = c;
            });
        std::optional<cg::LogLogPlot> depth;
        tasks.attempt("depth.png", [&] { depth = depthPlot(); });

        const fs::path out(flags.out);
        for (size_t i = 0; i < views.size(); ++i) {
            if (!pictures[i]) continue;
            const std::string stem = (out / views[i]->name).string();
            pictures[i]->savePng(stem + ".png", kPixelsPerMm);
            pictures[i]->saveSvg(stem + ".svg");
            std::printf("wrote %s.png\n", stem.c_str());
            const ViewSpec& s = views[i]->spec;
            if (s.projection == Projection::Perspective) {
                tasks.attempt("the fields of view of " + views[i]->name, [&] {
                    const double fovY =
                        s.fovIsHorizontal ? verticalFov(s.fovDegrees, aspect) : s.fovDegrees;
                    const glm::dvec2 window = viewWindowSize(fovY, aspect, 1);
                    std::printf("  perspective, %.2f deg across the height, %.2f across the "
                                "width; view window %.3f x %.3f at distance 1\n",
                                fovY, horizontalFov(fovY, aspect), window.x, window.y);
                });
            } else {
                std::printf("  orthographic, view window %.3f x %.3f\n", s.height * aspect,
                            s.height);
            }
        }
        if (depth) {
            depth->savePng((out / "depth.png").string(), 800, 560);
            std::printf("wrote %s\n", (out / "depth.png").c_str());
        }
        if (flags.study) tasks.attempt("study.csv and study.png", [&] { runStudy(out); });
        tasks.finish(); // exit code 2 naming what is left, once the pictures are written
    });
}
