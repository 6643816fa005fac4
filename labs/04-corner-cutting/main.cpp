// Lab 04-corner-cutting driver (given): reads a polygon from a points file, cuts its corners
// with your functions and draws it on the 2D test bed's graph paper; with --window the test bed
// lets you edit the points and set the steps live; with --study it measures how fast the cut
// polygons approach the limit curve.
//
// clang-format off
//   tools/labs run 04-corner-cutting                    out/04-corner-cutting/corner_cutting.png, .svg
//   tools/labs run 04-corner-cutting -- --steps 6       six steps instead of four
//   tools/labs run 04-corner-cutting -- --points labs/04-corner-cutting/data/star.txt --closed
//   tools/labs run 04-corner-cutting -- --window        the test bed: click, drag, delete points
//   tools/labs run 04-corner-cutting -- --study         also study.csv and study.png
// clang-format on
//
// Points files: one point a line, "x y" in mm on the 160 x 120 mm paper, '#' starts a comment.
// After --window, the edited points are saved as points.txt beside the picture.
#include "cg/cli.h"
#include "cg/error.h"
#include "cg/plot.h"
#include "cg/points_file.h"
#include "cg/task_survey.h"
#include "cg/testbed.h"
#include "cg/timing.h"
#include "corner_cutting.h"
#include "picture.h"

#include <glm/geometric.hpp>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace cornercut;

namespace {

constexpr int kMaxWindowSteps = 10; // the window's slider: more is slow to draw 60 times a second

// Calls each task once on a trivial input, so a run lists every unwritten task; the driver then
// draws what the written tasks allow and names the rest.
cg::TaskSurvey surveyCornerTasks() {
    const std::vector<Point> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    // clang-format off
    return cg::TaskSurvey("04-corner-cutting", {
        {"04.1", "one step, closed polygon", [&] { cutCornersClosed(square); }},
        {"04.2", "one step, open polygon", [&] { cutCornersOpen(square); }},
        {"04.3", "repeated steps", [&] { cornerCut(square, true, 1); }},
        {"04.4", "the limit curve", [&] { limitCurve(square, true, 0.5); }},
    });
    // clang-format on
}

// How far the polygon cut `steps` times is from the limit curve: the largest distance from a
// cut point to the curve point of the same parameter. Point m of the n 2^k cut points belongs
// at u = (m - 1/2) / 2^k (closed) or (m + 1/2) / 2^k (open), in the pieces of limitCurve: its
// control points are those of the cut polygon in the same way (§4.6), halving the spacing.
double distanceToLimit(const std::vector<Point>& points, bool closed, const std::vector<Point>& cut,
                       int steps) {
    const double scale = std::ldexp(1.0, -steps); // 1 / 2^steps
    double worst = 0;
    for (std::size_t m = 0; m < cut.size(); ++m) {
        const double u = (double(m) + (closed ? -0.5 : 0.5)) * scale;
        worst = std::max(worst, glm::distance(cut[m], limitCurve(points, closed, u)));
    }
    return worst;
}

// Steps 0, 1, ...: points, distance to the limit curve and the time per cut, while the count
// stays under 2^18 (a thousandth of a second to a few each).
void runStudy(const std::vector<Point>& points, bool closed, const fs::path& out, bool quiet) {
    cg::CsvTable csv({"steps", "points", "distance_mm", "ratio_to_previous", "seconds"});
    std::vector<double> counts, distances, reference;
    if (!quiet)
        std::printf("\nsteps %10s %14s %8s %12s\n", "points", "distance mm", "ratio", "seconds");
    double previous = 0;
    for (int k = 0; points.size() >= 2 && (points.size() << k) <= (std::size_t(1) << 18); ++k) {
        std::vector<Point> cut;
        const double seconds = cg::medianSeconds(5, [&] { cut = cornerCut(points, closed, k); });
        const double d = distanceToLimit(points, closed, cut, k);
        const double ratio = k > 0 && d > 0 ? previous / d : NAN;
        csv.addRow({std::to_string(k), std::to_string(cut.size()), cg::CsvTable::number(d),
                    cg::CsvTable::number(ratio), cg::CsvTable::number(seconds)});
        if (!quiet)
            std::printf("%5d %10zu %14.6g %8.3f %12.3g\n", k, cut.size(), d, ratio, seconds);
        counts.push_back(double(cut.size()));
        distances.push_back(d);
        previous = d;
    }
    for (double c : counts)
        reference.push_back(distances.front() * std::pow(counts.front() / c, 2));
    cg::LogLogPlot plot("Corner cutting: distance to the limit curve (quadratic B-spline)",
                        "points after the steps (n 2^steps)", "largest distance to the curve (mm)");
    plot.add("corner-cut polygon", counts, distances);
    plot.add("4x nearer per step: (n / points)^2", counts, reference, true);
    plot.setLegendCorner(cg::Corner::TopRight);
    cg::saveStudy(out, csv, {{"study.png", plot}});
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Corner cutting on the 2D test bed (book chapter 4)", "04-corner-cutting");
    cg::CommonFlags flags;
    cg::addCommonFlags(app, flags, cg::kOut | cg::kWindow | cg::kStudy | cg::kQuiet);
    std::string pointsFile = std::string(CG_LAB_DATA_DIR) + "/polyline.txt";
    int steps = 4;
    bool closed = false;
    app.add_option("--points", pointsFile, "Points file: \"x y\" in mm a line, # comments");
    app.add_option("--steps", steps, "Corner-cutting steps (n points become n 2^steps)");
    app.add_flag("--closed", closed, "Cut a closed polygon (the last point joins the first)");

    return cg::runMain(app, argc, argv, [&] {
        cg::TaskSurvey tasks = surveyCornerTasks();
        std::vector<Point> points = cg::readPointsFile(pointsFile);
        cg::TestBedOptions bed;
        bed.title = "04-corner-cutting: click to add, drag to move, right-click to delete";
        bed.widthMm = kPaperWidthMm;
        bed.heightMm = kPaperHeightMm;
        bed.pixelsPerMm = kPixelsPerMm;
        const cg::TestBedDraw draw = [&](cg::Canvas& c, const std::vector<Point>& p) {
            drawCornerCutting(c, p, closed, steps);
        };
        // Drawn once first: it refuses too many steps before a window opens, and the window
        // opens only when the cutting tasks are written.
        const bool drawable = tasks.attempt("corner_cutting.png",
                                            [&] { (void)cg::testBedPicture(bed, points, draw); });
        if (flags.window && drawable) {
            steps = std::min(steps, kMaxWindowSteps);
            cg::runTestBed(bed, points, draw, [&] {
                // The slider stops where the next step would pass kMaxPoints.
                int most = 0;
                while (most < kMaxWindowSteps &&
                       (std::max<std::size_t>(points.size(), 1) << (most + 1)) <= kMaxPoints)
                    ++most;
                steps = std::min(steps, most);
                bool changed = ImGui::SliderInt("steps", &steps, 0, most);
                changed |= ImGui::Checkbox("closed", &closed);
                return changed;
            });
        } else if (flags.window) {
            tasks.skip("the test bed's window", {"04.1", "04.2", "04.3"});
        }

        const fs::path out(flags.out);
        fs::create_directories(out);
        if (drawable) {
            const cg::Canvas picture = cg::testBedPicture(bed, points, draw);
            picture.savePng((out / "corner_cutting.png").string(), kPixelsPerMm);
            picture.saveSvg((out / "corner_cutting.svg").string());
            std::printf("wrote %s and .svg\n", (out / "corner_cutting.png").c_str());
        }
        if (flags.window) {
            cg::writePointsFile((out / "points.txt").string(), points,
                                "edited in the 04-corner-cutting test bed");
            std::printf("wrote %s\n", (out / "points.txt").c_str());
        }
        tasks.attempt("the distance to the limit curve", [&] {
            const std::vector<Point> cut = cornerCut(points, closed, steps);
            const double d = points.empty() ? 0.0 : distanceToLimit(points, closed, cut, steps);
            std::printf("%zu %s points cut %d times make %zu; they are within %.3g mm of the "
                        "limit curve\n",
                        points.size(), closed ? "closed" : "open", steps, cut.size(), d);
        });
        if (flags.study)
            tasks.attempt("study.csv and study.png",
                          [&] { runStudy(points, closed, out, flags.quiet); });
        tasks.finish(); // exit code 2 naming what is left, once the pictures are written
    });
}
