// Lab 22-splines driver (given): reads a control polygon from a points file and draws the
// lab's curves over it with your functions, on the 2D test bed's graph paper: one picture per
// kind of curve. With --window the test bed lets you drag the points and switch the curve live;
// with --study it measures the three ways of evaluating a Bézier curve against an exact value.
//
// clang-format off
//   tools/labs run 22-splines                       out/22-splines/*.png: five pictures
//   tools/labs run 22-splines -- --window           the test bed: drag points, pick the curve
//   tools/labs run 22-splines -- --window --curve bspline
//   tools/labs run 22-splines -- --points labs/22-splines/data/blob.txt --closed
//   tools/labs run 22-splines -- --steps 5          the subdivision picture after 5 steps
//   tools/labs run 22-splines -- --study            also study.csv, study.png, study_time.png
// clang-format on
//
// Points files: one point a line, "x y" in mm on the 160 x 120 mm paper, '#' starts a comment.
// After --window, the edited points are saved as points.txt beside the pictures.
#include "cg/cli.h"
#include "cg/error.h"
#include "cg/plot.h"
#include "cg/points_file.h"
#include "cg/task_survey.h"
#include "cg/testbed.h"
#include "cg/timing.h"
#include "continuity.h"
#include "picture.h"
#include "splines.h"

#include <glm/geometric.hpp>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace splines;

namespace {

constexpr int kMaxSteps = 16;      // --steps: more is refused by the flag (and kMaxPoints)
constexpr int kMaxWindowSteps = 8; // the window's slider: 8 steps make 256 times the segments

// Calls each task once on a trivial input, so a run lists every unwritten task; the driver then
// draws what the written tasks allow and names the rest.
cg::TaskSurvey surveySplineTasks() {
    const Points square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    // clang-format off
    return cg::TaskSurvey("22-splines", {
        {"22.1", "the Hermite segment", [] { hermite({0, 0}, {1, 0}, {1, 1}, {0, 1}, 0.5); }},
        {"22.2", "de Casteljau", [&] { deCasteljau(square, 0.5); }},
        {"22.3", "the Bernstein basis", [] { bernstein(3, 1, 0.5); }},
        {"22.3", "the Bernstein sum", [&] { bezierBernstein(square, 0.5); }},
        {"22.4", "the power basis", [&] { bezierToPower(square); }},
        {"22.4", "Horner's rule", [&] { horner(square, 0.5); }},
        {"22.5", "locating a segment", [] { locateSegment(1, false, 0.5); }},
        {"22.5", "uniform Catmull-Rom", [&] { catmullRomUniform(square, false, 0, 0.5); }},
        {"22.6", "Catmull-Rom with knots", [&] { catmullRom(square, false, 0.5, 0, 0.5); }},
        {"22.7", "the B-spline basis", [] { bsplineBasis(0.5); }},
        {"22.7", "the B-spline segment", [&] { bspline(square, false, 0, 0.5); }},
        {"22.8", "a subdivision step", [&] { subdivideStep(square, false); }},
        {"22.8", "repeated subdivision", [&] { subdivide(square, false, 1); }},
    });
    // clang-format on
}

// The tasks each picture draws through (for the window, when its first curve cannot be drawn).
std::vector<std::string> tasksFor(Curve curve) {
    switch (curve) {
    case Curve::CatmullRom:
        return {"22.1", "22.5"};
    case Curve::Parameterizations:
        return {"22.1", "22.5", "22.6"};
    case Curve::Bezier:
        return {"22.2"};
    case Curve::BSpline:
        return {"22.7"};
    case Curve::Subdivision:
        return {"22.8"};
    }
    return {};
}

// ---------------------------------------------------------------- printed results

void printJoints(const char* what, const JointJumps& j) {
    std::printf("%-24s %zu joints: largest jump in position %.2g mm, velocity %.2g mm, "
                "acceleration %.2g mm (per unit t)\n",
                what, j.joints, j.position, j.velocity, j.acceleration);
}

// How far the subdivided polygon is from the B-spline of the original points: point m of the
// polygon after k steps (m with two neighbours) belongs at u = (m - 1) / 2^k, where its own
// curve point (its neighbours / 6 + 2/3 of itself) is; the largest distance of the two.
double distanceToBSpline(const Points& points, bool closed, const Points& fine, int steps) {
    const std::size_t segments = segmentCount(points.size(), closed);
    const double scale = std::ldexp(1.0, -steps);
    double worst = 0;
    for (std::size_t m = closed ? 0 : 1; m + (closed ? 0 : 1) < fine.size(); ++m) {
        const SegmentParameter at = locateSegment(segments, closed, (double(m) - 1) * scale);
        worst = std::max(worst, glm::distance(fine[m], bspline(points, closed, at.segment, at.t)));
    }
    return worst;
}

// ---------------------------------------------------------------- the study

// The study's curve: one cubic, Q(t) with the control points below (whole mm), written as a
// Bézier curve of degree n >= 3 by degree elevation, P_i = sum_j C(3, j) C(n - 3, i - j) / C(n, i)
// Q_j: the same curve for every n. Its control points are rounded to double; its exact value
// at t = k / 1024 is a dyadic rational of 30 + 8 bits, which long double holds exactly.
const glm::dvec2 kStudyCubic[4] = {{10, 10}, {40, 110}, {120, -90}, {150, 60}};
constexpr int kStudyT = 1024; // t = 0, 1/1024, ..., 1

long double choose(int n, int k) {
    if (k < 0 || k > n) return 0;
    long double c = 1;
    for (int j = 1; j <= k; ++j)
        c = c * (n - k + j) / j;
    return c;
}

// The control points of degree n, rounded to double; `rounding` is the largest distance a point
// moved in the rounding, so the rounded polygon's curve is within `rounding` of the cubic (the
// Bernstein weights are positive and sum to 1).
Points elevatedCubic(int n, double& rounding) {
    Points p(std::size_t(n) + 1);
    rounding = 0;
    for (int i = 0; i <= n; ++i) {
        long double x = 0, y = 0;
        for (int j = 0; j <= 3; ++j) {
            const long double w = choose(3, j) * choose(n - 3, i - j) / choose(n, i);
            x += w * kStudyCubic[j].x;
            y += w * kStudyCubic[j].y;
        }
        p[std::size_t(i)] = Point(double(x), double(y));
        rounding = std::max(rounding, double(std::hypot(x - double(x), y - double(y))));
    }
    return p;
}

// Q(k / 1024) exactly: the Bernstein sum of the cubic in long double, every term exact.
void exactCubic(int k, long double& ex, long double& ey) {
    const long double t = (long double)k / kStudyT, s = 1 - t;
    const long double w[4] = {s * s * s, 3 * s * s * t, 3 * s * t * t, t * t * t};
    ex = ey = 0;
    for (int j = 0; j < 4; ++j) {
        ex += w[j] * kStudyCubic[j].x;
        ey += w[j] * kStudyCubic[j].y;
    }
}

// The largest distance from the exact curve over the 1025 values of t, in long double.
template <typename Evaluate> double largestError(const Evaluate& evaluate) {
    long double worst = 0;
    for (int k = 0; k <= kStudyT; ++k) {
        long double ex, ey;
        exactCubic(k, ex, ey);
        const Point p = evaluate(double(k) / kStudyT);
        worst = std::max(worst, std::hypot((long double)p.x - ex, (long double)p.y - ey));
    }
    return double(worst);
}

void runStudy(const fs::path& out, bool quiet) {
    const std::vector<int> degrees = {3, 4, 6, 8, 12, 16, 24, 32, 48, 64, 96};
    cg::CsvTable csv({"degree", "rounding_mm", "decasteljau_mm", "bernstein_mm", "horner_mm",
                      "decasteljau_ns", "bernstein_ns", "horner_ns"});
    std::map<std::string, std::vector<double>> error, nanoseconds;
    std::vector<double> xs, rounding;
    if (!quiet)
        std::printf("\n%6s %10s | %11s %11s %11s | %9s %9s %9s\n", "degree", "rounding",
                    "de Casteljau", "Bernstein", "Horner", "dC ns", "B ns", "H ns");
    for (int n : degrees) {
        // The floor: the rounding of the control points alone may move the curve this much.
        double floor = 0;
        const Points control = elevatedCubic(n, floor);
        const std::map<std::string, std::function<Point(double)>> methods = {
            {"de Casteljau", [&](double t) { return deCasteljau(control, t); }},
            {"Bernstein", [&](double t) { return bezierBernstein(control, t); }},
            {"Horner", [&, power = bezierToPower(control)](double t) { return horner(power, t); }},
        };
        std::vector<std::string> row = {std::to_string(n), cg::CsvTable::number(floor)};
        std::vector<double> errs, times;
        for (const char* name : {"de Casteljau", "Bernstein", "Horner"}) {
            const auto& f = methods.at(name);
            const double e = largestError(f);
            volatile double sink = 0;
            const double seconds = cg::medianSeconds(5, [&] {
                Point sum(0.0);
                for (int k = 0; k <= kStudyT; ++k)
                    sum += f(double(k) / kStudyT);
                sink = sink + sum.x;
            });
            // Horner's time leaves out the conversion to the power basis, done once per curve.
            const double ns = seconds / (kStudyT + 1) * 1e9;
            error[name].push_back(e);
            nanoseconds[name].push_back(ns);
            errs.push_back(e);
            times.push_back(ns);
        }
        for (double e : errs)
            row.push_back(cg::CsvTable::number(e));
        for (double t : times)
            row.push_back(cg::CsvTable::number(t));
        csv.addRow(row);
        xs.push_back(n);
        rounding.push_back(floor);
        if (!quiet)
            std::printf("%6d %10.2g | %11.2g %11.2g %11.2g | %9.3g %9.3g %9.3g\n", n, floor,
                        errs[0], errs[1], errs[2], times[0], times[1], times[2]);
    }
    cg::LogLogPlot plot("Evaluating one cubic as a Bezier curve of degree n", "degree n",
                        "largest distance from the exact curve (mm)");
    for (const char* name : {"de Casteljau", "Bernstein", "Horner"})
        plot.add(name, xs, error[name]);
    plot.add("the control points' own rounding", xs, rounding, true);
    cg::LogLogPlot time("Evaluating a Bezier curve of degree n: time per point", "degree n",
                        "nanoseconds per point (median of 5 runs of 1025 points)");
    for (const char* name : {"de Casteljau", "Bernstein", "Horner"})
        time.add(name, xs, nanoseconds[name]);
    time.setLegendCorner(cg::Corner::TopLeft);
    cg::saveStudy(out, csv, {{"study.png", plot}, {"study_time.png", time}});
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Spline curves and subdivision curves on the 2D test bed (book chapter 22)",
                 "22-splines");
    cg::CommonFlags flags;
    cg::addCommonFlags(app, flags, cg::kOut | cg::kWindow | cg::kStudy | cg::kQuiet);
    std::string pointsFile = std::string(CG_LAB_DATA_DIR) + "/polyline.txt";
    std::string curveName = "parameterizations";
    int steps = 3;
    bool closed = false;
    std::vector<std::string> names;
    for (const CurveInfo& c : kCurves)
        names.push_back(c.name);
    app.add_option("--points", pointsFile, "Points file: \"x y\" in mm a line, # comments");
    app.add_option("--curve", curveName, "The curve the window shows first")
        ->check(CLI::IsMember(names));
    app.add_option("--steps", steps, "Subdivision steps for subdivision.png")
        ->check(CLI::Range(0, kMaxSteps));
    app.add_flag("--closed", closed, "Closed curves (the last point joins the first)");

    return cg::runMain(app, argc, argv, [&] {
        cg::TaskSurvey tasks = surveySplineTasks();
        Points points = cg::readPointsFile(pointsFile);
        int shown = 0;
        for (std::size_t k = 0; k < kCurves.size(); ++k)
            if (curveName == kCurves[k].name) shown = int(k);
        cg::TestBedOptions bed;
        bed.title = "22-splines: drag a point to move it, click to add, right-click to delete";
        bed.widthMm = kPaperWidthMm;
        bed.heightMm = kPaperHeightMm;
        bed.pixelsPerMm = kPixelsPerMm;
        auto drawer = [&](Curve curve) -> cg::TestBedDraw {
            return [&, curve](cg::Canvas& c, const Points& p) {
                drawSplines(c, p, curve, closed, steps);
            };
        };

        // Each picture is drawn once first (it refuses too many subdivision steps before a
        // window opens); the window opens only when the curve it shows first can be drawn.
        std::vector<bool> drawable(kCurves.size());
        for (std::size_t k = 0; k < kCurves.size(); ++k)
            drawable[k] = tasks.attempt(kCurves[k].picture, [&] {
                (void)cg::testBedPicture(bed, points, drawer(kCurves[k].curve));
            });
        if (flags.window && drawable[std::size_t(shown)]) {
            steps = std::min(steps, kMaxWindowSteps);
            cg::runTestBed(
                bed, points,
                [&](cg::Canvas& c, const Points& p) {
                    drawSplines(c, p, kCurves[std::size_t(shown)].curve, closed, steps);
                },
                [&] {
                    bool changed = false;
                    for (std::size_t k = 0; k < kCurves.size(); ++k)
                        if (drawable[k])
                            changed |= ImGui::RadioButton(kCurves[k].what, &shown, int(k));
                    changed |= ImGui::Checkbox("closed", &closed);
                    if (kCurves[std::size_t(shown)].curve == Curve::Subdivision) {
                        // The slider stops where the next step would pass kMaxPoints.
                        int most = 0;
                        while (most < kMaxWindowSteps && (std::max<std::size_t>(points.size(), 1)
                                                          << (most + 1)) <= kMaxPoints)
                            ++most;
                        steps = std::min(steps, most);
                        changed |= ImGui::SliderInt("steps", &steps, 0, most);
                    }
                    return changed;
                });
        } else if (flags.window) {
            tasks.skip("the test bed's window", tasksFor(kCurves[std::size_t(shown)].curve));
        }

        const fs::path out(flags.out);
        fs::create_directories(out);
        for (std::size_t k = 0; k < kCurves.size(); ++k) {
            if (!drawable[k]) continue;
            const cg::Canvas picture = cg::testBedPicture(bed, points, drawer(kCurves[k].curve));
            picture.savePng((out / kCurves[k].picture).string(), kPixelsPerMm);
            if (!flags.quiet) std::printf("wrote %s\n", (out / kCurves[k].picture).c_str());
        }
        if (flags.window) {
            cg::writePointsFile((out / "points.txt").string(), points,
                                "edited in the 22-splines test bed");
            std::printf("wrote %s\n", (out / "points.txt").c_str());
        }

        const std::size_t segments = segmentCount(points.size(), closed);
        tasks.attempt("the uniform Catmull-Rom joints", [&] {
            printJoints(
                "uniform Catmull-Rom:",
                jointJumps([&](std::size_t i,
                               double t) { return catmullRomUniform(points, closed, i, t); },
                           segments, closed));
        });
        tasks.attempt("the B-spline joints", [&] {
            printJoints(
                "uniform cubic B-spline:",
                jointJumps([&](std::size_t i, double t) { return bspline(points, closed, i, t); },
                           segments, closed));
        });
        tasks.attempt("the distance to the B-spline", [&] {
            if (segments == 0) return;
            const Points fine = subdivide(points, closed, steps);
            std::printf("%zu %s points subdivided %d times make %zu; they are within %.3g mm of "
                        "the B-spline\n",
                        points.size(), closed ? "closed" : "open", steps, fine.size(),
                        distanceToBSpline(points, closed, fine, steps));
        });
        if (flags.study)
            tasks.attempt("study.csv, study.png and study_time.png",
                          [&] { runStudy(out, flags.quiet); });
        tasks.finish(); // exit code 2 naming what is left, once the pictures are written
    });
}
