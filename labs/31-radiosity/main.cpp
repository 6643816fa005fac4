// Lab 31-radiosity driver (given): builds the box's patches, computes their form factors and
// solves for the radiosity with your code, and draws the box as the camera of lab 32 sees it.
//
//   tools/labs run 31-radiosity                           out/31-radiosity/box.png, lamp.png
//   tools/labs run 31-radiosity -- --subdivisions 12      finer patches (12 x 12 per wall)
//   tools/labs run 31-radiosity -- --shading smooth       B interpolated across the patches
//   tools/labs run 31-radiosity -- --solver jacobi        Jacobi instead of Gauss-Seidel
//   tools/labs run 31-radiosity -- --grey 0.99 --closed   a closed grey box that reflects 99%
//   tools/labs run 31-radiosity -- --window               look around the solved box
//   tools/labs run 31-radiosity -- --study                study.csv, study_patches.png,
//                                                         study_sweeps.png
#include "box.h"
#include "cg/cli.h"
#include "cg/error.h"
#include "cg/explorer.h"
#include "cg/image.h"
#include "cg/plot.h"
#include "cg/progress.h"
#include "cg/task_survey.h"
#include "cg/timing.h"
#include "picture.h"
#include "radiosity.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <imgui.h>
#include <optional>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace lab31;

namespace {

// Calls each task once on a trivial input, so a run lists every unwritten task.
cg::TaskSurvey surveyRadiosityTasks() {
    const Patch floor, ceiling{{0, 0, 1}, {0, 1, 0}, {1, 0, 0}};
    const std::vector<Patch> two = {floor, ceiling};
    const FormFactors f(2);
    // clang-format off
    return cg::TaskSurvey("31-radiosity", {
        {"31.1", "the differential form factor",
         [] { differentialFormFactor({0, 0, 0}, {0, 0, 1}, {0, 0, 1}, {0, 0, -1}); }},
        {"31.1", "the form factor by quadrature", [&] { formFactorByQuadrature(floor, ceiling, 1); }},
        {"31.2", "the point-to-patch form factor",
         [&] { pointToPatchFormFactor({0.5, 0.5, 0}, {0, 0, 1}, ceiling); }},
        {"31.2", "the form factor, inner integral exact", [&] { formFactor(floor, ceiling, 1); }},
        {"31.3", "the form factor matrix", [&] { formFactorMatrix(two, 1); }},
        {"31.4", "Jacobi iteration", [&] { solveJacobi(two, f); }},
        {"31.5", "Gauss-Seidel iteration", [&] { solveGaussSeidel(two, f); }},
    });
    // clang-format on
}

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

using Solver = Solution (*)(const std::vector<Patch>&, const FormFactors&, const SolveOptions&);

// ---------------------------------------------------------------- the study

// Probes: a 48 x 48 grid of points on the floor and on the back wall. A solution's error is the
// RMS difference of the radiance B / pi of the patches holding them from a fine solution's,
// over the RMS of the fine solution's.
std::vector<std::pair<Wall, glm::dvec3>> probePoints() {
    std::vector<std::pair<Wall, glm::dvec3>> probes;
    const int k = 48;
    for (int a = 0; a < k; ++a)
        for (int b = 0; b < k; ++b) {
            const double u = -1 + 2 * (a + 0.5) / k, v = 2 * (b + 0.5) / k;
            probes.push_back({Wall::Floor, {u, 0.0, v - 1.0}});
            probes.push_back({Wall::Back, {u, v, -1.0}});
        }
    return probes;
}

std::vector<glm::dvec3> probe(const Box& box, const std::vector<glm::dvec3>& b,
                              const std::vector<std::pair<Wall, glm::dvec3>>& probes) {
    std::vector<glm::dvec3> values;
    for (const auto& [wall, point] : probes) values.push_back(b.at(patchAt(box, wall, point)));
    return values;
}

double relativeRms(const std::vector<glm::dvec3>& got, const std::vector<glm::dvec3>& want) {
    double num = 0, den = 0;
    for (size_t i = 0; i < got.size(); ++i) {
        const glm::dvec3 d = got[i] - want[i];
        num += glm::dot(d, d);
        den += glm::dot(want[i], want[i]);
    }
    return std::sqrt(num / den);
}

// Largest |B - want| over patches and channels, over the largest want.
double relativeMax(const std::vector<glm::dvec3>& got, const std::vector<glm::dvec3>& want) {
    double num = 0, den = 0;
    for (size_t i = 0; i < got.size(); ++i)
        for (int c = 0; c < 3; ++c) {
            num = std::max(num, std::abs(got[i][c] - want[i][c]));
            den = std::max(den, std::abs(want[i][c]));
        }
    return num / den;
}

void runStudy(const fs::path& out, int quadrature, bool quiet) {
    cg::CsvTable csv({"study", "box", "solver", "subdivisions", "patches", "sweeps",
                      "relative_error", "median_seconds"});
    const auto probes = probePoints();
    const std::vector<int> ns = {1, 2, 3, 4, 6, 8};
    const int fine = 16;
    cg::Progress progress("study", long(ns.size()) + 3, quiet);

    // 1. Patches: error against time, the form factors and a converged solve together.
    std::printf("\nthe Cornell box, Gauss-Seidel to 1e-9: error of B / pi on the floor and back "
                "wall against a %d x %d solution\n",
                fine, fine);
    const Box fineBox = cornellBox({fine});
    const std::vector<glm::dvec3> reference =
        probe(fineBox,
              solveGaussSeidel(fineBox.patches, formFactorMatrix(fineBox.patches, quadrature),
                               {1e-12, 100000})
                  .radiosity,
              probes);
    progress.advance();
    cg::LogLogPlot patchesPlot("The Cornell box: error against time, by patch count",
                               "seconds (form factors and a solve to 1e-9)",
                               "relative RMS error of B on floor and back wall");
    for (const auto& [name, solve] : {std::pair<const char*, Solver>{"Gauss-Seidel", solveGaussSeidel},
                                      {"Jacobi", solveJacobi}}) {
        std::vector<double> xs, ys;
        for (int n : ns) {
            const Box box = cornellBox({n});
            Solution s;
            const double t = cg::medianSeconds(3, [&] {
                s = solve(box.patches, formFactorMatrix(box.patches, quadrature), {1e-9, 100000});
            });
            const double e = relativeRms(probe(box, s.radiosity, probes), reference);
            xs.push_back(t);
            ys.push_back(e);
            csv.addRow({"patches", "cornell", name, cg::CsvTable::number(n),
                        cg::CsvTable::number(double(box.patches.size())),
                        cg::CsvTable::number(s.sweeps), cg::CsvTable::number(e),
                        cg::CsvTable::number(t)});
            std::printf("  %-12s n = %2d: %4zu patches, %3d sweeps, error %.3g, %.3g s\n", name, n,
                        box.patches.size(), s.sweeps, e, t);
        }
        patchesPlot.add(name, xs, ys);
        progress.advance();
    }
    patchesPlot.setLegendCorner(cg::Corner::BottomLeft);

    // 2. Sweeps: the error after k sweeps against the converged solution, Jacobi against
    // Gauss-Seidel, in the Cornell box and in a closed grey box that reflects 95%.
    cg::LogLogPlot sweepsPlot("Jacobi against Gauss-Seidel: error after k sweeps (4 x 4 patches)",
                              "sweeps k", "largest relative error of B");
    std::printf("\nerror after k sweeps against the converged solution (n = 4):\n");
    for (const auto& [boxName, options] :
         {std::pair<const char*, BoxOptions>{"cornell", {4}}, {"grey 0.95, closed", {4, true, 0.95}}}) {
        const Box box = cornellBox(options);
        const FormFactors f = formFactorMatrix(box.patches, quadrature);
        const std::vector<glm::dvec3> converged =
            solveGaussSeidel(box.patches, f, {1e-14, 1000000}).radiosity;
        for (const auto& [name, solve] :
             {std::pair<const char*, Solver>{"Gauss-Seidel", solveGaussSeidel},
              {"Jacobi", solveJacobi}}) {
            std::vector<double> xs, ys;
            for (int k = 1; k <= 1024; k *= 2) {
                Solution s;
                const double t = cg::medianSeconds(3, [&] { s = solve(box.patches, f, {0.0, k}); });
                const double e = relativeMax(s.radiosity, converged);
                xs.push_back(k);
                ys.push_back(e);
                csv.addRow({"sweeps", boxName, name, "4",
                            cg::CsvTable::number(double(box.patches.size())),
                            cg::CsvTable::number(k), cg::CsvTable::number(e),
                            cg::CsvTable::number(t)});
            }
            std::printf("  %-18s %-12s error after 1, 8, 64 sweeps: %.3g, %.3g, %.3g\n", boxName,
                        name, ys[0], ys[3], ys[6]);
            sweepsPlot.add(std::string(name) + ", " + boxName, xs, ys);
        }
        progress.advance();
    }
    sweepsPlot.setYDecades({-16, 0});
    sweepsPlot.setLegendCorner(cg::Corner::BottomLeft);
    cg::saveStudy(out, csv, {{"study_patches.png", patchesPlot}, {"study_sweeps.png", sweepsPlot}});
}

// A flag's number, checked as every reader checks one (cg/error.h), within [lo, hi].
CLI::Validator numberIn(double lo, double hi, const std::string& unit) {
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            double value = 0;
            const std::string why = cg::numberProblem(text, value, unit);
            if (!why.empty()) return why;
            if (value >= lo && value <= hi) return "";
            char range[96];
            std::snprintf(range, sizeof range, "from %g to %g, not ", lo, hi);
            return range + text;
        },
        "");
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Radiosity: form factors, Jacobi and Gauss-Seidel (book §31.10)", "31-radiosity");
    cg::CommonFlags flags;
    flags.width = 256;
    flags.height = 256;
    cg::addCommonFlags(app, flags,
                       cg::kOut | cg::kWidth | cg::kHeight | cg::kWindow | cg::kStudy | cg::kQuiet);
    BoxOptions box;
    box.subdivisions = 6;
    app.add_option("--subdivisions", box.subdivisions, "Patches along each wall (n x n per wall)")
        ->check(CLI::Range(1, 64))
        ->capture_default_str();
    int quadrature = 4;
    app.add_option("--quadrature", quadrature,
                   "Cells along each side of a patch for the form factors' outer integral")
        ->check(CLI::Range(1, 32))
        ->capture_default_str();
    std::string solverName = "gauss-seidel";
    app.add_option("--solver", solverName, "gauss-seidel or jacobi")
        ->check(CLI::IsMember({"gauss-seidel", "jacobi"}))
        ->capture_default_str();
    SolveOptions solve;
    app.add_option("--tolerance", solve.tolerance,
                   "Stop when a sweep changes no B by more than this times the largest E")
        ->check(numberIn(1e-15, 0.1, ""))
        ->capture_default_str();
    std::string shadingName = "flat";
    app.add_option("--shading", shadingName, "flat (one colour per patch) or smooth (bilinear)")
        ->check(CLI::IsMember({"flat", "smooth"}))
        ->capture_default_str();
    app.add_flag("--closed", box.closed, "Close the box with a white front wall");
    app.add_option("--grey", box.grey, "Every wall this reflectance instead of lab 32's colours")
        ->check(numberIn(0.0, 0.9999, ""));

    return cg::runMain(app, argc, argv, [&] {
        const Box scene = cornellBox(box); // checks the options before any task runs
        cg::TaskSurvey tasks = surveyRadiosityTasks();
        const fs::path out(flags.out);
        fs::create_directories(out);
        std::printf("the box: %zu patches (%d x %d per wall)%s%s\n", scene.patches.size(),
                    box.subdivisions, box.subdivisions, box.closed ? ", closed" : "",
                    box.grey >= 0 ? ", grey" : "");
        tasks.attempt("lamp.png", [&] {
            const cg::Image lamp = renderLampView(scene, flags.width, flags.height);
            cg::saveImage(lamp, (out / "lamp.png").string());
            std::printf("wrote %s\n", (out / "lamp.png").c_str());
        });
        tasks.attempt("box.png", [&] {
            auto start = std::chrono::steady_clock::now();
            const FormFactors f = formFactorMatrix(scene.patches, quadrature);
            const double formSeconds = secondsSince(start);
            double worstRow = 0;
            for (int i = 0; i < f.size; ++i) {
                double row = 0;
                for (int j = 0; j < f.size; ++j) row += f(i, j);
                worstRow = std::max(worstRow, std::abs(row - 1));
            }
            std::printf("form factors: %.3g s (%d x %d cells per patch)%s%.2g\n", formSeconds,
                        quadrature, quadrature,
                        box.closed ? "; largest |row sum - 1| " : "; open box, largest 1 - row sum ",
                        worstRow);
            start = std::chrono::steady_clock::now();
            const Solver solver = solverName == "jacobi" ? Solver(solveJacobi) : solveGaussSeidel;
            const Solution s = solver(scene.patches, f, solve);
            std::printf("%s: %d sweeps, %s, %.3g s\n", solverName.c_str(), s.sweeps,
                        s.converged ? "converged" : "NOT converged", secondsSince(start));
            int smooth = shadingName == "smooth";
            cg::Image image = renderBox(scene, s.radiosity, flags.width, flags.height,
                                        smooth ? Shading::Smooth : Shading::Flat);
            if (flags.window) {
                // Look around the solved box: turning the camera needs no new solve.
                float yaw = 0, pitch = 0;
                cg::runExplorer(
                    "31-radiosity: box.png, live",
                    [&] {
                        image = renderBox(scene, s.radiosity, flags.width, flags.height,
                                          smooth ? Shading::Smooth : Shading::Flat,
                                          orbitCamera(yaw, pitch));
                        return image;
                    },
                    [&] {
                        bool changed = ImGui::RadioButton("flat", &smooth, 0);
                        ImGui::SameLine();
                        changed |= ImGui::RadioButton("smooth", &smooth, 1);
                        ImGui::SetNextItemWidth(160);
                        changed |= ImGui::SliderFloat("yaw", &yaw, -180.0f, 180.0f, "%.0f deg");
                        ImGui::SetNextItemWidth(160);
                        changed |= ImGui::SliderFloat("pitch", &pitch, -80.0f, 80.0f, "%.0f deg");
                        return changed;
                    });
            }
            cg::saveImage(image, (out / "box.png").string());
            std::printf("wrote %s\n", (out / "box.png").c_str());
            for (Wall w : {Wall::Lamp, Wall::Floor, Wall::Ceiling, Wall::Back, Wall::Left,
                           Wall::Right}) {
                glm::dvec3 sum(0.0);
                double area = 0;
                for (size_t i = 0; i < scene.patches.size(); ++i)
                    if (scene.walls[i] == w) {
                        sum += scene.patches[i].area() * s.radiosity[i];
                        area += scene.patches[i].area();
                    }
                std::printf("  %-8s mean B (%.4g, %.4g, %.4g) W/m^2\n", wallName(w),
                            sum.x / area, sum.y / area, sum.z / area);
            }
        });
        if (flags.study)
            tasks.attempt("study.csv and its plots", [&] { runStudy(out, quadrature, flags.quiet); });
        tasks.finish();
    });
}
