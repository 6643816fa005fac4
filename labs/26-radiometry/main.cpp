// Lab 26-radiometry driver (given): prints your solid angles, irradiances and reflectances
// beside the exact values, draws the irradiance over the receiving plane (your closed form and
// your Monte Carlo estimate side by side) and the Fresnel curves against Schlick's, and with
// --study measures how the error of the two estimators of Task 26.3 falls with the samples;
// --window shows the irradiance live, the light's size and height and the samples on sliders.
//
//   tools/labs run 26-radiometry                          out/26-radiometry/irradiance.png,
//                                                         fresnel.png
//   tools/labs run 26-radiometry -- --light-radius 2      a larger light (m)
//   tools/labs run 26-radiometry -- --study               also study.csv and study.png
//   tools/labs run 26-radiometry -- --window              the irradiance live, on sliders
#include "cg/cli.h"
#include "cg/error.h"
#include "cg/explorer.h"
#include "cg/image.h"
#include "cg/plot.h"
#include "cg/task_survey.h"
#include "cg/timing.h"
#include "pictures.h"
#include "radiometry.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <imgui.h>
#include <optional>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace rad;

namespace {

// Calls each task once on a trivial input, so a run lists every unwritten task.
cg::TaskSurvey surveyRadiometryTasks() {
    cg::Rng rng(1);
    const DiskLight light;
    // clang-format off
    return cg::TaskSurvey("26-radiometry", {
        {"26.1", "the solid angle of a disk", [] { diskSolidAngle(1, 1); }},
        {"26.1", "the solid angle of a triangle",
         [] { triangleSolidAngle({1, 0, 0}, {0, 1, 0}, {0, 0, 1}); }},
        {"26.2", "the irradiance from a disk", [&] { diskIrradiance(light, 0); }},
        {"26.3", "area to solid angle", [] { areaToSolidAnglePdf(1, 1, 1); }},
        {"26.3", "the estimate by area", [&] { estimateIrradianceArea(light, {}, 1, rng); }},
        {"26.3", "the estimate by solid angle",
         [&] { estimateIrradianceSolidAngle(light, {}, 1, rng); }},
        {"26.4", "Fresnel's s and p reflectances", [] { fresnel(1, 1, 1.5); }},
        {"26.4", "the unpolarized reflectance", [] { fresnelUnpolarized(1, 1, 1.5); }},
        {"26.4", "Schlick's approximation", [] { schlick(1, 1, 1.5); }},
    });
    // clang-format on
}

void printNumbers(const DiskLight& light, int samples, uint64_t seed, cg::TaskSurvey& tasks) {
    const double r = light.radiusM, h = light.heightM;
    std::printf("light: a disk of radius %g m at height %g m, radiance %g W/(m^2 sr)\n", r, h,
                light.radiance);
    tasks.attempt("the solid angles", [&] {
        std::printf("  disk seen from the receiver below its centre: %.12g sr\n",
                    diskSolidAngle(r, h));
        // One octant of the sphere: 4 pi / 8.
        std::printf("  the triangle (1,0,0), (0,1,0), (0,0,1): %.12g sr (an octant, pi/2 = %.12g)\n",
                    triangleSolidAngle({1, 0, 0}, {0, 1, 0}, {0, 0, 1}), M_PI / 2);
    });
    tasks.attempt("the closed-form irradiance", [&] {
        for (double a : {0.0, h, 4 * h})
            std::printf("  irradiance at offset %g m: %.12g W/m^2\n", a, diskIrradiance(light, a));
    });
    tasks.attempt("the Monte Carlo irradiance", [&] {
        for (double a : {0.0, h}) {
            const double exact = diskIrradiance(light, a);
            cg::Rng rng(seed);
            const cg::RunningStats byArea = estimateIrradianceArea(light, {a, 0, 0}, samples, rng);
            const cg::RunningStats byCone =
                estimateIrradianceSolidAngle(light, {a, 0, 0}, samples, rng);
            std::printf("  offset %g m, %d samples: by area %.6g +- %.2g (z %+.2f), by solid "
                        "angle %.6g +- %.2g (z %+.2f)\n",
                        a, samples, byArea.mean(), byArea.standardError(),
                        cg::zScore(byArea, exact), byCone.mean(), byCone.standardError(),
                        cg::zScore(byCone, exact));
        }
    });
    tasks.attempt("the reflectances", [&] {
        for (double degrees : {0.0, 45.0, 60.0, 89.0}) {
            const double c = std::cos(degrees * M_PI / 180);
            std::printf("  %4.0f deg, air to glass: Fresnel %.6f, Schlick %.6f; glass to air: "
                        "Fresnel %.6f, Schlick %.6f\n",
                        degrees, fresnelUnpolarized(c, 1, 1.5), schlick(c, 1, 1.5),
                        fresnelUnpolarized(c, 1.5, 1), schlick(c, 1.5, 1));
        }
    });
}

// ---------------------------------------------------------------- the study

// RMSE over seeds of both estimators at three receivers, against the closed form, and the
// median time of one estimate.
void runStudy(const fs::path& out, uint64_t seed) {
    const int seeds = 24;
    struct Case {
        const char* name;
        DiskLight light;
        double offsetM;
    };
    const std::vector<Case> cases = {
        {"r = h, below the centre", {1.0, 1.0, 1.0}, 0.0},
        {"r = h, below the rim", {1.0, 1.0, 1.0}, 1.0},
        {"r = 10 h, below the centre", {10.0, 1.0, 1.0}, 0.0},
    };
    using Estimator = cg::RunningStats (*)(const DiskLight&, const glm::dvec3&, int, cg::Rng&);
    const std::pair<const char*, Estimator> estimators[] = {
        {"area", estimateIrradianceArea}, {"solid angle", estimateIrradianceSolidAngle}};
    cg::CsvTable csv({"case", "estimator", "samples", "relative_rmse", "median_seconds"});
    cg::LogLogPlot plot("Irradiance from a disk light: error against samples", "samples N",
                        "relative RMSE over 24 seeds");
    std::printf("\nrelative RMSE against the number of samples (24 seeds each):\n");
    for (const Case& c : cases) {
        const double exact = diskIrradiance(c.light, c.offsetM);
        for (const auto& [name, estimate] : estimators) {
            std::vector<double> ns, rmse;
            for (int e = 4; e <= 14; e += 2) {
                const int n = 1 << e;
                double squared = 0;
                for (int s = 0; s < seeds; ++s) {
                    cg::Rng rng(seed + 1000 * uint64_t(s), 26);
                    const double err = estimate(c.light, {c.offsetM, 0, 0}, n, rng).mean() - exact;
                    squared += err * err;
                }
                ns.push_back(n);
                rmse.push_back(std::sqrt(squared / seeds) / exact);
                cg::Rng rng(seed);
                const double t =
                    cg::medianSeconds(5, [&] { estimate(c.light, {c.offsetM, 0, 0}, n, rng); });
                csv.addRow({c.name, name, cg::CsvTable::number(n),
                            cg::CsvTable::number(rmse.back()), cg::CsvTable::number(t)});
            }
            std::printf("  %-28s by %-12s relative RMSE at N = %d: %.3g\n", c.name, name,
                        int(ns.back()), rmse.back());
            plot.add(std::string(c.name) + ", " + name, ns, rmse);
        }
    }
    plot.setYDecades({-4, 1}); // room below the lines for the legend
    plot.setLegendCorner(cg::Corner::BottomLeft);
    cg::saveStudy(out, csv, {{"study.png", plot}});
}

// The irradiance picture of the driver (both halves once Task 26.3 is written, the closed form
// alone before), made again as the sliders change the light and the samples per pixel.
void runWindow(DiskLight& light, int width, int& spp, uint64_t seed, cg::TaskSurvey& tasks) {
    if (!tasks.written({"26.2"})) {
        tasks.skip("the window", {"26.2"});
        return;
    }
    const bool estimate = tasks.written({"26.3"});
    float radiusM = float(light.radiusM), heightM = float(light.heightM);
    cg::runExplorer(
        "26-radiometry: a disk light's irradiance, live",
        [&] {
            const cg::Image closedForm = analyticIrradianceMap(light, width);
            if (!estimate) return closedForm;
            return sideBySide(closedForm, monteCarloIrradianceMap(light, width, spp, seed).mean);
        },
        [&] {
            bool changed = false;
            ImGui::SetNextItemWidth(200);
            if (ImGui::SliderFloat("light radius (m)", &radiusM, 0.01f, 10.0f, "%.3g",
                                   ImGuiSliderFlags_Logarithmic)) {
                light.radiusM = radiusM;
                changed = true;
            }
            ImGui::SetNextItemWidth(200);
            if (ImGui::SliderFloat("light height (m)", &heightM, 0.01f, 10.0f, "%.3g",
                                   ImGuiSliderFlags_Logarithmic)) {
                light.heightM = heightM;
                changed = true;
            }
            if (estimate) {
                ImGui::SetNextItemWidth(200);
                changed |= ImGui::SliderInt("samples per pixel", &spp, 1, 1024, "%d",
                                            ImGuiSliderFlags_Logarithmic);
            }
            return changed;
        });
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Radiometry: solid angle, irradiance, Fresnel (book chapter 26)", "26-radiometry");
    cg::CommonFlags flags;
    flags.width = 96;
    flags.spp = 64;
    cg::addCommonFlags(app, flags,
                       cg::kOut | cg::kWidth | cg::kSpp | cg::kSeed | cg::kWindow | cg::kStudy |
                           cg::kQuiet);
    // CLI::Range would print its bounds as 0.000000: say them as they are.
    const CLI::Validator lengthM(
        [](std::string& text) -> std::string {
            double value = 0;
            const std::string why = cg::numberProblem(text, value, "metres");
            if (!why.empty()) return why;
            return value >= 1e-9 && value <= 1e9 ? "" : "a length from 1e-9 to 1e9 m, not " + text;
        },
        "1e-9..1e9 m");
    DiskLight light;
    app.add_option("--light-radius", light.radiusM, "Radius of the disk light, m")
        ->check(lengthM)
        ->capture_default_str();
    app.add_option("--light-height", light.heightM, "Height of the light above the receiver, m")
        ->check(lengthM)
        ->capture_default_str();
    int samples = 100000;
    app.add_option("--samples", samples, "Samples per printed Monte Carlo estimate")
        ->check(CLI::Range(1, 100000000))
        ->capture_default_str();

    return cg::runMain(app, argc, argv, [&] {
        cg::TaskSurvey tasks = surveyRadiometryTasks();
        if (flags.window) runWindow(light, flags.width, flags.spp, flags.seed, tasks); // they stay
        // Make every picture before writing any.
        std::optional<cg::Image> analytic, irradiance;
        std::optional<cg::Canvas> curves;
        tasks.attempt("irradiance.png", [&] {
            const cg::Image closedForm = analyticIrradianceMap(light, flags.width);
            irradiance = sideBySide(
                closedForm, monteCarloIrradianceMap(light, flags.width, flags.spp, flags.seed).mean);
        });
        // Without Task 26.3, the closed form's half alone.
        if (!irradiance)
            tasks.attempt("irradiance-analytic.png",
                          [&] { analytic = analyticIrradianceMap(light, flags.width); });
        tasks.attempt("fresnel.png", [&] { curves = fresnelPicture(); });
        const fs::path out(flags.out);
        for (auto [image, name] : {std::pair{&irradiance, "irradiance.png"},
                                   std::pair{&analytic, "irradiance-analytic.png"}}) {
            if (!*image) continue;
            cg::saveImage(**image, (out / name).string());
            std::printf("wrote %s\n", (out / name).c_str());
        }
        if (curves) {
            curves->savePng((out / "fresnel.png").string(), kPicturePixelsPerMm);
            std::printf("wrote %s\n", (out / "fresnel.png").c_str());
        }
        printNumbers(light, samples, flags.seed, tasks);
        if (flags.study)
            tasks.attempt("study.csv and study.png", [&] { runStudy(out, flags.seed); });
        tasks.finish();
    });
}
