// Lab 28-color driver (given): the chromaticity diagram with sRGB's gamut and a reflectance's
// colour on it, the ramps between pairs of colours in four spaces, and that reflectance's
// colour in numbers under D65 and A, all through your functions. With --study it measures how
// the colour of spectra changes with the spectral step (5 to 40 nm) against a 1 nm reference;
// with --window it shows the diagram live, the ring moving as sliders shape a reflectance.
//
// clang-format off
//   tools/labs run 28-color                       out/28-color/chromaticity.png and ramps_*.png
//   tools/labs run 28-color -- --spectrum labs/28-color/data/leaf.txt
//   tools/labs run 28-color -- --size 400         a larger diagram
//   tools/labs run 28-color -- --window           the diagram live: a band of reflectance
//   tools/labs run 28-color -- --study            also study.csv, study.png, study_time.png
// clang-format on
//
// Reflectance files: one sample a line, "nm reflectance", even steps, '#' starts a comment.
#include "cg/cli.h"
#include "cg/error.h"
#include "cg/explorer.h"
#include "cg/image.h"
#include "cg/plot.h"
#include "cg/spectrum.h"
#include "cg/task_survey.h"
#include "cg/timing.h"
#include "color.h"
#include "picture.h"
#include "spectrum_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <imgui.h>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace color;

namespace {

// Calls each task once on a trivial input, so a run lists every unwritten task; the driver then
// draws what the written tasks allow and names the rest.
cg::TaskSurvey surveyColorTasks() {
    const cg::WavelengthGrid g = cg::wavelengthGrid(500, 510, 5);
    const cg::Spectrum one = cg::constantSpectrum(g, 1);
    const cg::ColourMatchingFunctions cmf = cg::cie1931(g);
    const RGB grey(0.5);
    // clang-format off
    return cg::TaskSurvey("28-color", {
        {"28.1", "light's XYZ", [=] { lightXYZ(one, cmf); }},
        {"28.1", "a lit surface's XYZ", [=] { objectXYZ(one, one, cmf); }},
        {"28.2", "chromaticity", [] { chromaticity(XYZ(1.0)); }},
        {"28.2", "XYZ from chromaticity", [] { fromChromaticity(kD65White, 1); }},
        {"28.3", "the RGB to XYZ matrix", [] { rgbToXYZMatrix(kSrgbRed, kSrgbGreen, kSrgbBlue, kD65White); }},
        {"28.3", "linear sRGB to XYZ", [=] { linearSrgbToXYZ(grey); }},
        {"28.3", "XYZ to linear sRGB", [] { xyzToLinearSrgb(kD65WhiteXYZ); }},
        {"28.4", "sRGB encoding", [] { srgbEncode(0.5); }},
        {"28.4", "sRGB decoding", [] { srgbDecode(0.5); }},
        {"28.5", "the gamut test", [=] { inSrgbGamut(grey); }},
        {"28.5", "clipping", [=] { clipToGamut(grey); }},
        {"28.5", "desaturating into the gamut", [=] { desaturateToGamut(grey); }},
        {"28.6", "XYZ to L*a*b*", [] { xyzToLab(kD65WhiteXYZ, kD65WhiteXYZ); }},
        {"28.6", "L*a*b* to XYZ", [] { labToXYZ({50, 0, 0}, kD65WhiteXYZ); }},
        {"28.6", "the colour difference", [] { deltaE76({50, 0, 0}, {60, 0, 0}); }},
        {"28.7", "RGB to HSV", [=] { rgbToHsv(grey); }},
        {"28.7", "HSV to RGB", [] { hsvToRgb({0, 0, 0.5}); }},
        {"28.7", "RGB to HLS", [=] { rgbToHls(grey); }},
        {"28.7", "HLS to RGB", [] { hlsToRgb({0, 0.5, 0}); }},
        {"28.8", "interpolation", [=] { interpolate(grey, grey, 0.5, Space::LinearRgb); }},
    });
    // clang-format on
}

// ---------------------------------------------------------------- printed results

const cg::WavelengthGrid kPrintGrid = cg::wavelengthGrid(360, 830, 1); // the observer's own

void printColour(const char* illuminantName, const cg::Spectrum& reflectance,
                 const cg::Spectrum& illuminant, const std::string& heading, bool quiet) {
    const cg::ColourMatchingFunctions cmf = cg::cie1931(kPrintGrid);
    const XYZ c = objectXYZ(reflectance, illuminant, cmf);
    const Chromaticity xy = chromaticity(c);
    if (quiet) return;
    if (!heading.empty()) std::printf("%s:\n", heading.c_str());
    std::printf("under %-3s  XYZ (%.4f, %.4f, %.4f)  x %.4f y %.4f\n", illuminantName, c.x, c.y,
                c.z, xy.x, xy.y);
}

void printScreenColour(const cg::Spectrum& reflectance, bool quiet) {
    const XYZ c = objectXYZ(reflectance, cg::cieD65(), cg::cie1931(kPrintGrid));
    const RGB linear = xyzToLinearSrgb(c);
    const RGB shown = desaturateToGamut(linear);
    const Lab lab = xyzToLab(c, kD65WhiteXYZ);
    if (quiet) return;
    std::printf("on the screen (D65): linear sRGB (%.4f, %.4f, %.4f)%s, 8-bit sRGB (%d, %d, %d), "
                "L*a*b* (%.2f, %.2f, %.2f)\n",
                linear.r, linear.g, linear.b, inSrgbGamut(linear) ? "" : " (out of gamut)",
                int(std::lround(255 * srgbEncode(shown.r))),
                int(std::lround(255 * srgbEncode(shown.g))),
                int(std::lround(255 * srgbEncode(shown.b))), lab.L, lab.a, lab.b);
}

// ---------------------------------------------------------------- the window

// The reflectance the diagram marks: the file's, or a band the window's sliders shape (a
// Gaussian bump over a floor), seen under D65 or A.
struct Marked {
    int source = 0;       // 0: the file's reflectance; 1: the band
    int illuminant = 0;   // 0: D65; 1: A
    float centreNm = 550; // the band's peak
    float widthNm = 40;   // its standard deviation
    float floor = 0.05f, peak = 0.8f;
};

cg::Spectrum bandReflectance(const Marked& m) {
    const cg::WavelengthGrid g = kPrintGrid;
    std::vector<double> v(g.count);
    for (std::size_t i = 0; i < g.count; ++i) {
        const double z = (g.nm(i) - m.centreNm) / m.widthNm;
        v[i] = m.floor + (m.peak - m.floor) * std::exp(-0.5 * z * z);
    }
    return cg::Spectrum(g, v);
}

// The ring's place, or none for a black reflectance (no chromaticity: x and y are 0 / 0).
std::vector<Chromaticity> markOf(const Marked& m, const cg::Spectrum& file) {
    const cg::Spectrum reflectance = m.source == 0 ? file : bandReflectance(m);
    const cg::Spectrum light = m.illuminant == 1 ? cg::cieA(kPrintGrid) : cg::cieD65();
    const XYZ c = objectXYZ(reflectance, light, cg::cie1931(kPrintGrid));
    if (!(c.x + c.y + c.z > 0)) return {};
    return {chromaticity(c)};
}

// The diagram, made again whenever a slider moves; chromaticity.png is then written with the
// window's last settings.
void runWindow(Marked& m, const cg::Spectrum& file, int size, cg::TaskSurvey& tasks) {
    if (!tasks.written({"28.1", "28.2", "28.3", "28.5"})) {
        tasks.skip("the window", {"28.1", "28.2", "28.3", "28.5"});
        return;
    }
    cg::runExplorer(
        "28-color: a reflectance's chromaticity, live",
        [&] { return chromaticityDiagram(size, markOf(m, file)); },
        [&] {
            bool changed = ImGui::RadioButton("the file's reflectance", &m.source, 0);
            ImGui::SameLine();
            changed |= ImGui::RadioButton("a band", &m.source, 1);
            changed |= ImGui::RadioButton("under D65", &m.illuminant, 0);
            ImGui::SameLine();
            changed |= ImGui::RadioButton("under A", &m.illuminant, 1);
            if (m.source == 1) {
                ImGui::SetNextItemWidth(200);
                changed |= ImGui::SliderFloat("peak at (nm)", &m.centreNm, 380, 720, "%.0f");
                ImGui::SetNextItemWidth(200);
                changed |= ImGui::SliderFloat("width (nm)", &m.widthNm, 2, 200, "%.0f");
                ImGui::SetNextItemWidth(200);
                changed |= ImGui::SliderFloat("floor", &m.floor, 0, 1);
                ImGui::SetNextItemWidth(200);
                changed |= ImGui::SliderFloat("peak", &m.peak, 0, 1);
            }
            return changed;
        });
}

// ---------------------------------------------------------------- the study

// The study's reflectances: smooth ones (sigmoids and wide bumps, like most paints and
// leaves) and narrow ones (bumps 5 to 15 nm wide, like inks and filters), on a 1 nm grid.
std::vector<std::pair<std::string, cg::Spectrum>> studySpectra(const cg::Spectrum& file) {
    const cg::WavelengthGrid g = cg::wavelengthGrid(360, 830, 1);
    std::vector<std::pair<std::string, cg::Spectrum>> out;
    auto make = [&](const std::string& name, auto f) {
        std::vector<double> v(g.count);
        for (std::size_t i = 0; i < g.count; ++i)
            v[i] = f(g.nm(i));
        out.emplace_back(name, cg::Spectrum(g, v));
    };
    for (double edge = 420; edge <= 660; edge += 40)
        make("smooth",
             [edge](double nm) { return 0.05 + 0.8 / (1 + std::exp(-(nm - edge) / 15)); });
    for (double centre = 420; centre <= 660; centre += 40)
        make("smooth", [centre](double nm) {
            return 0.05 + 0.7 * std::exp(-0.5 * std::pow((nm - centre) / 40, 2));
        });
    for (double width : {5.0, 10.0, 15.0})
        for (double centre = 440; centre <= 640; centre += 50)
            make("narrow", [=](double nm) {
                return 0.02 + 0.9 * std::exp(-0.5 * std::pow((nm - centre) / width, 2));
            });
    out.emplace_back("file", file.resampled(g));
    return out;
}

void runStudy(const fs::path& out, const cg::Spectrum& file, bool quiet) {
    const auto spectra = studySpectra(file);
    struct Illuminant {
        const char* name;
        cg::Spectrum at1nm;
    };
    const cg::WavelengthGrid fine = cg::wavelengthGrid(360, 830, 1);
    const Illuminant illuminants[] = {{"D65", cg::cieD65().resampled(fine)}, {"A", cg::cieA(fine)}};
    // The reference: every spectrum at the observer's own 1 nm over its whole range.
    const cg::ColourMatchingFunctions cmfFine = cg::cie1931(fine);
    auto labOf = [](const cg::Spectrum& r, const cg::Spectrum& s,
                    const cg::ColourMatchingFunctions& cmf) {
        const XYZ white = objectXYZ(cg::constantSpectrum(cmf.xBar.grid, 1), s, cmf);
        return xyzToLab(objectXYZ(r, s, cmf), white);
    };
    std::vector<std::vector<Lab>> reference(2);
    for (int k = 0; k < 2; ++k)
        for (const auto& [name, r] : spectra)
            reference[std::size_t(k)].push_back(labOf(r, illuminants[k].at1nm, cmfFine));

    // The steps: 380-780 nm (CIE 15's range for tables) at 1 nm (the range alone), 5, 10, 20 and
    // 40 nm. The reflectances and illuminants are sampled at the grid's wavelengths.
    const std::vector<double> steps = {1, 5, 10, 20, 40};
    cg::CsvTable csv({"step_nm", "samples", "smooth_max_dE", "narrow_max_dE", "mean_dE",
                      "microseconds_per_colour"});
    std::vector<double> xs, smoothMax, narrowMax, means, micros;
    if (!quiet)
        std::printf("\n%8s %8s | %12s %12s %9s | %10s\n", "step nm", "samples", "smooth max",
                    "narrow max", "mean dE", "us/colour");
    for (double step : steps) {
        const cg::WavelengthGrid g = cg::wavelengthGrid(380, 780, step);
        const cg::ColourMatchingFunctions cmf = cg::cie1931(g);
        double worstSmooth = 0, worstNarrow = 0, sum = 0;
        int n = 0;
        std::vector<cg::Spectrum> sampled, lights;
        for (const auto& [name, r] : spectra)
            sampled.push_back(r.resampled(g));
        for (const Illuminant& il : illuminants)
            lights.push_back(il.at1nm.resampled(g));
        for (int k = 0; k < 2; ++k)
            for (std::size_t i = 0; i < spectra.size(); ++i) {
                const double e = deltaE76(labOf(sampled[i], lights[std::size_t(k)], cmf),
                                          reference[std::size_t(k)][i]);
                (spectra[i].first == "narrow" ? worstNarrow : worstSmooth) =
                    std::max(spectra[i].first == "narrow" ? worstNarrow : worstSmooth, e);
                sum += e;
                ++n;
            }
        volatile double sink = 0;
        const double seconds = cg::medianSeconds(7, [&] {
            for (int k = 0; k < 2; ++k)
                for (const cg::Spectrum& r : sampled)
                    sink = sink + objectXYZ(r, lights[std::size_t(k)], cmf).y;
        });
        const double us = seconds / double(2 * sampled.size()) * 1e6;
        csv.addRow({cg::CsvTable::number(step), std::to_string(g.count),
                    cg::CsvTable::number(worstSmooth), cg::CsvTable::number(worstNarrow),
                    cg::CsvTable::number(sum / n), cg::CsvTable::number(us)});
        xs.push_back(step);
        smoothMax.push_back(worstSmooth);
        narrowMax.push_back(worstNarrow);
        means.push_back(sum / n);
        micros.push_back(us);
        if (!quiet)
            std::printf("%8g %8zu | %12.3g %12.3g %9.3g | %10.3g\n", step, g.count, worstSmooth,
                        narrowMax.back(), sum / n, us);
    }
    cg::LogLogPlot plot("Colour error against the spectral step (380-780 nm; D65 and A)",
                        "spectral step (nm)", "Delta E*ab against 1 nm over 360-830 nm");
    plot.add("narrow bands, largest", xs, narrowMax);
    plot.add("smooth spectra, largest", xs, smoothMax);
    plot.add("all, mean", xs, means);
    plot.add("just noticeable (about 1)", {xs.front(), xs.back()}, {1.0, 1.0}, true);
    cg::LogLogPlot time("Time against colour error", "microseconds per colour (median of 7 runs)",
                        "mean Delta E*ab");
    time.add("5 steps: 1, 5, 10, 20, 40 nm", micros, means);
    time.setLegendCorner(cg::Corner::TopRight);
    cg::saveStudy(out, csv, {{"study.png", plot}, {"study_time.png", time}});
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("From spectra to screen colours: XYZ, chromaticity, sRGB, L*a*b*, HSV (book "
                 "chapter 28)",
                 "28-color");
    cg::CommonFlags flags;
    cg::addCommonFlags(app, flags, cg::kOut | cg::kWindow | cg::kStudy | cg::kQuiet);
    std::string spectrumFile = std::string(CG_LAB_DATA_DIR) + "/tomato.txt";
    int size = kDiagramWidth;
    app.add_option("--spectrum", spectrumFile,
                   "Reflectance file: \"nm reflectance\" a line, even steps, # comments");
    app.add_option("--size", size, "Width of chromaticity.png in pixels")
        ->check(CLI::Range(40, 2000));

    return cg::runMain(app, argc, argv, [&] {
        const cg::Spectrum reflectance = readReflectanceFile(spectrumFile); // bad input first
        cg::TaskSurvey tasks = surveyColorTasks();
        const fs::path out(flags.out);
        fs::create_directories(out);

        Marked marked;
        if (flags.window) runWindow(marked, reflectance, size, tasks); // its last settings stay
        tasks.attempt("chromaticity.png", [&] {
            std::vector<Chromaticity> marks;
            if (tasks.written({"28.1"})) marks = markOf(marked, reflectance);
            const cg::Image diagram = chromaticityDiagram(size, marks);
            cg::saveImage(diagram, (out / "chromaticity.png").string());
            if (!flags.quiet) std::printf("wrote %s\n", (out / "chromaticity.png").c_str());
        });
        for (const SpaceInfo& s : kSpaces)
            tasks.attempt(s.picture, [&] {
                const cg::Image image = ramps(s.space);
                cg::saveImage(image, (out / s.picture).string());
                if (!flags.quiet) std::printf("wrote %s\n", (out / s.picture).c_str());
            });

        tasks.attempt("the colour under D65", [&] {
            printColour("D65", reflectance, cg::cieD65(), spectrumFile, flags.quiet);
        });
        tasks.attempt("the colour under A", [&] {
            printColour("A", reflectance, cg::cieA(kPrintGrid), "", flags.quiet);
        });
        tasks.attempt("the colour on the screen",
                      [&] { printScreenColour(reflectance, flags.quiet); });
        if (flags.study)
            tasks.attempt("study.csv, study.png and study_time.png",
                          [&] { runStudy(out, reflectance, flags.quiet); });
        tasks.finish(); // exit code 2 naming what is left, once the pictures are written
    });
}
