// Lab 01-first-light driver (given): the lamp over the table of §1.3 in numbers and in two
// pictures, through your functions. It prints the irradiance and radiance under the lamp, the
// lamp's lumens and the photons per second at one pixel of a stated camera (§1.5.1), and writes
// physical.png (inverse-square and cosine laws) beside conventional.png (the linear falloff).
// With --study it measures 8-bit encoding error in the dark tones (linear against sRGB codes)
// and the error of a finite lamp's irradiance against the samples per point. With --window it
// shows either picture live, the lamp's height and the table's albedo on sliders.
//
// clang-format off
//   tools/labs run 01-first-light                          out/01-first-light/physical.png, ...
//   tools/labs run 01-first-light -- --lamp-height 0.2     the lamp closer to the table
//   tools/labs run 01-first-light -- --study               also study.csv, study.png, ...
//   tools/labs run 01-first-light -- --window              the pictures live, on sliders
// clang-format on
#include "cg/cli.h"
#include "cg/explorer.h"
#include "cg/image.h"
#include "cg/plot.h"
#include "cg/task_survey.h"
#include "cg/timing.h"
#include "first_light.h"
#include "table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <imgui.h>
#include <numbers>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace light;

namespace {

const glm::dvec3 kUp{0.0, 1.0, 0.0};

cg::TaskSurvey surveyTasks() {
    const glm::dvec3 lamp{0, 1, 0}, p{0, 0, 0};
    const cg::Spectrum s = cg::constantSpectrum(cg::wavelengthGrid(550, 560, 5), 1);
    // clang-format off
    return cg::TaskSurvey("01-first-light", {
        {"01.1", "irradiance", [=] { irradiance(100, lamp, p, kUp); }},
        {"01.2", "Lambertian radiance", [] { lambertianRadiance(1, 0.5); }},
        {"01.3", "a photon's energy", [] { photonEnergyJ(550); }},
        {"01.3", "photons per second", [=] { photonRate(s); }},
        {"01.3", "lumens", [=] { luminousFluxLm(s, cg::cie1931()); }},
        {"01.3", "the power at a pixel", [] { pixelPowerW(1, 1, 1); }},
        {"01.4", "the conventional shade", [=] { conventionalShade({}, lamp, p, kUp, 0.5); }},
        {"01.5", "a finite lamp's irradiance", [=] { diskIrradianceEstimate({}, p, kUp, 1, 1); }},
    });
    // clang-format on
}

// The irradiance of a disk lamp (radius R, radiance L, facing down, at height h) at a point of
// the table a horizontal distance ρ from under its centre: the closed form of a disk parallel
// to the surface, E = (π L / 2) (1 - (h^2 + ρ^2 - R^2) / sqrt((h^2 + ρ^2 + R^2)^2 - 4 R^2 ρ^2)).
double diskIrradianceClosedForm(const DiskLamp& lamp, double rhoM) {
    const double h2 = lamp.centreM.y * lamp.centreM.y, r2 = lamp.radiusM * lamp.radiusM;
    const double p2 = rhoM * rhoM;
    return std::numbers::pi * lamp.radiance / 2 *
           (1 - (h2 + p2 - r2) / std::sqrt((h2 + p2 + r2) * (h2 + p2 + r2) - 4 * r2 * p2));
}

void printNumbers(const TableScene& scene) {
    const glm::dvec3 under{0.0, 0.0, 0.0};
    const double e = irradiance(scene.lampPowerW, scene.lampM(), under, kUp);
    const double l = lambertianRadiance(e, scene.albedo);
    const cg::Spectrum lamp = lampSpectrum(scene.lampPowerW);
    const double lumens = luminousFluxLm(lamp, cg::cie1931());
    const double pixelW = pixelPowerW(l, kApertureM2, kPixelSr);
    // The pixel's light has the lamp's spectrum (a grey table), scaled to its power.
    cg::Spectrum atPixel = lamp;
    for (double& v : atPixel.values)
        v *= pixelW / scene.lampPowerW;
    std::printf("lamp: %.4g W radiant over 360-830 nm (illuminant A's shape), %.4g lm, "
                "%.4g photons/s\n",
                scene.lampPowerW, lumens, photonRate(lamp));
    std::printf("under the lamp (%.4g m): irradiance %.6g W/m^2, table radiance %.6g W/(m^2 sr)\n",
                scene.lampHeightM, e, l);
    std::printf("one pixel (2 mm aperture, 2 um pixel at 4 mm): %.4g W, %.4g photons/s "
                "(%.4g photons in a 1/60 s exposure)\n",
                pixelW, photonRate(atPixel), photonRate(atPixel) / 60);
}

// ---------------------------------------------------------------- the study

void runStudy(const fs::path& out, const TableScene& scene, bool quiet) {
    // Part 1: 8-bit codes of the dark tones. Display values from 1e-4 to 1 (log spaced); the
    // relative error of the value each code stands for, linear codes against sRGB codes.
    cg::CsvTable enc(
        {"display_value", "linear_code", "linear_rel_error", "srgb_code", "srgb_rel_error"});
    std::vector<double> vs, linErr, srgbErr;
    for (int i = 0; i <= 40; ++i) {
        const double v = std::pow(10.0, -4.0 + i / 10.0);
        const int lc = linearCode8(v), sc = srgbCode8(v);
        const double le = std::fabs(linearDecode8(lc) - v) / v;
        const double se = std::fabs(srgbDecode8(sc) - v) / v;
        enc.addRow({cg::CsvTable::number(v), std::to_string(lc), cg::CsvTable::number(le),
                    std::to_string(sc), cg::CsvTable::number(se)});
        vs.push_back(v);
        linErr.push_back(std::max(le, 1e-4));
        srgbErr.push_back(std::max(se, 1e-4));
    }
    // The physical picture's own dark end: the table pixels whose 8-bit code stands for a value
    // more than 5% away from the pixel's own (a step a viewer can see in a smooth gradient).
    const cg::Image physical = renderPhysical(scene, 160, 120);
    int table = 0, linOff = 0, srgbOff = 0;
    for (std::size_t i = 0; i < physical.data.size(); i += 3)
        if (const double v = physical.data[i]; v > 0) {
            ++table;
            linOff += std::fabs(linearDecode8(linearCode8(v)) - v) > 0.05 * v;
            srgbOff += std::fabs(srgbDecode8(srgbCode8(v)) - v) > 0.05 * v;
        }
    // Part 2: a disk lamp of radius 0.1 m at the lamp's height with the point lamp's intensity
    // straight down (L π R^2 = Φ / 4π), against its closed form, at 5 points of the table.
    DiskLamp disk;
    disk.centreM = scene.lampM();
    disk.radiusM = 0.1;
    disk.radiance = scene.lampPowerW / (4 * std::numbers::pi) /
                    (std::numbers::pi * disk.radiusM * disk.radiusM);
    const std::vector<double> rhos = {0.0, 0.5, 1.0, 2.0, 4.0};
    cg::CsvTable spp({"samples", "rms_rel_error", "microseconds_per_point"});
    std::vector<double> ns, errs, micros;
    for (int n = 1; n <= 4096; n *= 4) {
        double sum2 = 0;
        int count = 0;
        for (uint64_t seed = 1; seed <= 16; ++seed)
            for (double rho : rhos) {
                const double est = diskIrradianceEstimate(disk, {rho, 0, 0}, kUp, n, seed);
                const double ref = diskIrradianceClosedForm(disk, rho);
                sum2 += (est - ref) * (est - ref) / (ref * ref);
                ++count;
            }
        volatile double sink = 0;
        const double seconds = cg::medianSeconds(5, [&] {
            for (double rho : rhos)
                sink = sink + diskIrradianceEstimate(disk, {rho, 0, 0}, kUp, n, 7);
        });
        const double rms = std::sqrt(sum2 / count), us = seconds / rhos.size() * 1e6;
        spp.addRow({std::to_string(n), cg::CsvTable::number(rms), cg::CsvTable::number(us)});
        ns.push_back(n);
        errs.push_back(rms);
        micros.push_back(us);
    }
    if (!quiet) {
        std::printf(
            "\nphysical.png at 160 x 120: of %d table pixels, %d (%.1f%%) are more than 5%% "
            "off in linear 8-bit codes, %d (%.1f%%) in sRGB codes\n",
            table, linOff, 100.0 * linOff / table, srgbOff, 100.0 * srgbOff / table);
        std::printf("relative error at display value 0.001: linear %.3g, sRGB %.3g\n",
                    std::fabs(linearDecode8(linearCode8(1e-3)) - 1e-3) / 1e-3,
                    std::fabs(srgbDecode8(srgbCode8(1e-3)) - 1e-3) / 1e-3);
        std::printf("%8s | %14s | %12s\n", "samples", "rms rel. error", "us/point");
        for (std::size_t i = 0; i < ns.size(); ++i)
            std::printf("%8g | %14.3g | %12.3g\n", ns[i], errs[i], micros[i]);
    }
    cg::LogLogPlot encPlot("8-bit codes: relative error of the value shown", "display value",
                           "relative error (floored at 1e-4)");
    encPlot.add("linear codes, round(255 v)", vs, linErr);
    encPlot.add("sRGB codes (as a PNG stores them)", vs, srgbErr);
    encPlot.setLegendCorner(cg::Corner::TopRight);
    cg::LogLogPlot time("Finite lamp: time against error", "microseconds per point (median of 5)",
                        "rms relative error against the closed form");
    time.add("1 to 4096 samples on the disk", micros, errs);
    time.setLegendCorner(cg::Corner::TopRight);
    enc.save((out / "study_encoding.csv").string());
    spp.save((out / "study.csv").string());
    encPlot.savePng((out / "study_encoding.png").string(), 800, 560);
    time.savePng((out / "study.png").string(), 800, 560);
    if (!quiet)
        for (const char* f : {"study.csv", "study.png", "study_encoding.csv", "study_encoding.png"})
            std::printf("wrote %s\n", (out / f).c_str());
}

// The window: the physical or the conventional picture, whichever is written, made again as the
// sliders move the lamp and change the table's albedo. The lamp's power divides out (both
// pictures are scaled to the white under the lamp), so it has no slider.
void runWindow(TableScene& scene, int width, int height, cg::TaskSurvey& tasks) {
    const bool physical = tasks.written({"01.1", "01.2"}), conventional = tasks.written({"01.4"});
    if (!physical && !conventional) {
        tasks.skip("the window", {"01.1", "01.2", "01.4"});
        return;
    }
    int shown = physical ? 0 : 1;
    float heightM = float(scene.lampHeightM), albedo = float(scene.albedo);
    cg::runExplorer(
        "01-first-light: the lamp over the table, live",
        [&] {
            return shown == 0 ? renderPhysical(scene, width, height)
                              : renderConventional(scene, width, height);
        },
        [&] {
            bool changed = false;
            if (physical && conventional) {
                changed |= ImGui::RadioButton("physical", &shown, 0);
                ImGui::SameLine();
                changed |= ImGui::RadioButton("conventional", &shown, 1);
            }
            ImGui::SetNextItemWidth(200);
            if (ImGui::SliderFloat("lamp height (m)", &heightM, 0.05f, 5.0f, "%.2f",
                                   ImGuiSliderFlags_Logarithmic)) {
                scene.lampHeightM = heightM;
                changed = true;
            }
            ImGui::SetNextItemWidth(200);
            if (ImGui::SliderFloat("albedo", &albedo, 0.0f, 1.0f)) {
                scene.albedo = albedo;
                changed = true;
            }
            return changed;
        });
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("The lamp over the table: irradiance, radiance, photons, display (book chapter 1)",
                 "01-first-light");
    cg::CommonFlags flags;
    flags.width = 160;
    flags.height = 120;
    cg::addCommonFlags(app, flags,
                       cg::kOut | cg::kWidth | cg::kHeight | cg::kWindow | cg::kStudy | cg::kQuiet);
    TableScene scene;
    app.add_option("--lamp-height", scene.lampHeightM, "Lamp height above the table, m")
        ->check(CLI::Range(0.0, 100.0));
    app.add_option("--power", scene.lampPowerW, "Lamp power, W (radiant)")
        ->check(CLI::Range(1e-6, 1e6));
    app.add_option("--albedo", scene.albedo, "The table's reflectance, in [0, 1]")
        ->check(CLI::Range(0.0, 1.0));

    return cg::runMain(app, argc, argv, [&] {
        cg::TaskSurvey tasks = surveyTasks();
        const fs::path out(flags.out);
        fs::create_directories(out);
        if (flags.window) runWindow(scene, flags.width, flags.height, tasks); // settings stay
        tasks.attempt("physical.png", [&] {
            const cg::Image image = renderPhysical(scene, flags.width, flags.height);
            cg::saveImage(image, (out / "physical.png").string());
            if (!flags.quiet) std::printf("wrote %s\n", (out / "physical.png").c_str());
        });
        tasks.attempt("conventional.png", [&] {
            const cg::Image image = renderConventional(scene, flags.width, flags.height);
            cg::saveImage(image, (out / "conventional.png").string());
            if (!flags.quiet) std::printf("wrote %s\n", (out / "conventional.png").c_str());
        });
        tasks.attempt("the numbers under the lamp", [&] {
            if (!flags.quiet) printNumbers(scene);
        });
        if (flags.study)
            tasks.attempt("study.csv, study.png, study_encoding.csv and study_encoding.png",
                          [&] { runStudy(out, scene, flags.quiet); });
        tasks.finish();
    });
}
