// Lab 05-perception driver (given): the stimuli of chapter 5 as pictures (Mach bands,
// simultaneous contrast, fine stripes beside their average), grey ramps even in luminance and
// even in L*, and how many steps of an 8- and a 10-bit ramp are big enough to see, all through
// your functions. With --study it counts the visible steps of ramps from 4 to 16 bits, coded
// linearly and with sRGB's curve; with --window it shows one stimulus with sliders.
//
// clang-format off
//   tools/labs run 05-perception                  out/05-perception/machbands.png, contrast.png, stripes.png, ramps.png
//   tools/labs run 05-perception -- --ramp-width 8 --left-surround 0.9
//   tools/labs run 05-perception -- --window      the stimuli, live
//   tools/labs run 05-perception -- --study       also study.csv, study.png, study_time.png
// clang-format on
//
// Every picture is width x width / 2 pixels, each pixel's grey its relative luminance (the
// display's white = 1), written sRGB-encoded as PNG files are.
#include "cg/cli.h"
#include "cg/error.h"
#include "cg/explorer.h"
#include "cg/image.h"
#include "cg/plot.h"
#include "cg/task_survey.h"
#include "cg/timing.h"
#include "perception.h"
#include "picture.h"

#include <cstdio>
#include <filesystem>
#include <imgui.h>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace perception;

namespace {

// Calls each task once on a trivial input, so a run lists every unwritten task.
cg::TaskSurvey surveyPerceptionTasks() {
    // clang-format off
    return cg::TaskSurvey("05-perception", {
        {"05.1", "L*", [] { lightness(40, kDisplayWhiteCdM2); }},
        {"05.1", "L*'s inverse", [] { luminanceFromLightness(50, kDisplayWhiteCdM2); }},
        {"05.2", "the ramps", [] { ramp(3, Spacing::Lightness, kDisplayWhiteCdM2); }},
        {"05.3", "the Mach bands", [] { machBands(4, 1, 2, 0.1, 0.9); }},
        {"05.4", "simultaneous contrast", [] { simultaneousContrast(3, 0.2, 0.1, 0.9); }},
        {"05.4", "the stripes", [] { brightnessStripes(4, 1, 2); }},
        {"05.5", "the visible steps", [] { visibleSteps({0, 40}, kDisplayWhiteCdM2, 1); }},
    });
    // clang-format on
}

// The stimuli's parameters, from the flags and then the window's sliders.
struct Stimuli {
    int width = 256;            // pixels; every picture is width x width / 2
    int rampWidth = 64;         // pixels, the Mach band ramp (a quarter of the width)
    float dark = 0.05f;         // relative luminance left of the ramp
    float light = 0.6f;         // relative luminance right of it
    float patch = 0.18f;        // relative luminance of simultaneous contrast's patches
    float leftSurround = 0.02f; // relative luminance
    float rightSurround = 0.7f; // relative luminance
    int period = 5;             // pixels: white one column in five, a fifth of white on average
    int steps = 16;             // bands in ramps.png
    double whiteCdM2 = kDisplayWhiteCdM2;
};

struct Picture {
    const char* name;
    const char* task;
    cg::Image (*make)(const Stimuli&);
};
const Picture kPictures[] = {
    {"machbands.png", "05.3",
     [](const Stimuli& s) {
         return machBands(s.width, s.width / 2, s.rampWidth, s.dark, s.light);
     }},
    {"contrast.png", "05.4",
     [](const Stimuli& s) {
         return simultaneousContrast(s.width / 2, s.patch, s.leftSurround, s.rightSurround);
     }},
    {"stripes.png", "05.4",
     [](const Stimuli& s) { return brightnessStripes(s.width, s.width / 2, s.period); }},
    {"ramps.png", "05.2",
     [](const Stimuli& s) { return rampsPicture(s.width, s.width / 2, s.steps, s.whiteCdM2); }},
};

// The window: one stimulus at a time, its parameters on sliders.
void runWindow(Stimuli& s, cg::TaskSurvey& tasks) {
    std::vector<int> shown; // indices into kPictures of those whose task is written
    for (int k = 0; k < 4; ++k)
        if (tasks.written({kPictures[k].task})) shown.push_back(k);
    if (shown.empty()) {
        tasks.skip("the window", {"05.2", "05.3", "05.4"});
        return;
    }
    int current = shown.front();
    cg::runExplorer(
        "05-perception: the stimuli, live", [&] { return kPictures[current].make(s); },
        [&] {
            bool changed = false;
            for (std::size_t k = 0; k < shown.size(); ++k) {
                if (k > 0) ImGui::SameLine();
                changed |= ImGui::RadioButton(kPictures[shown[k]].name, &current, shown[k]);
            }
            ImGui::SetNextItemWidth(200);
            if (current == 0) {
                changed |= ImGui::SliderInt("ramp width (px)", &s.rampWidth, 1, s.width - 1);
                changed |= ImGui::SliderFloat("dark (Y/Yn)", &s.dark, 0, 1);
                changed |= ImGui::SliderFloat("light (Y/Yn)", &s.light, 0, 1);
            } else if (current == 1) {
                changed |= ImGui::SliderFloat("patch (Y/Yn)", &s.patch, 0, 1);
                changed |= ImGui::SliderFloat("left surround (Y/Yn)", &s.leftSurround, 0, 1);
                changed |= ImGui::SliderFloat("right surround (Y/Yn)", &s.rightSurround, 0, 1);
            } else if (current == 2) {
                changed |= ImGui::SliderInt("period (px)", &s.period, 2, 16);
            } else {
                changed |= ImGui::SliderInt("steps", &s.steps, 2, 64);
            }
            return changed;
        });
}

// The banding of the finest ramps 8- and 10-bit frame buffers show, coded both ways.
void printBanding(double whiteCdM2, double jnd, bool quiet) {
    for (int bits : {8, 10})
        for (Encoding e : {Encoding::Linear, Encoding::Srgb}) {
            const Steps st = visibleSteps(quantizedRamp(bits, e, whiteCdM2), whiteCdM2, jnd);
            if (!quiet)
                std::printf("%2d-bit %-6s ramp: %4d of %5d steps above %.2g L*, largest %.3f L*\n",
                            bits, encodingName(e), st.visible, (1 << bits) - 1, jnd,
                            st.largestLstar);
        }
}

// ---------------------------------------------------------------- the study

void runStudy(const fs::path& out, double whiteCdM2, double jnd, bool quiet) {
    cg::CsvTable csv({"bits", "encoding", "steps", "visible_steps", "largest_step_lstar",
                      "microseconds_per_ramp"});
    cg::LogLogPlot plot("The largest step of a black-to-white ramp against its bit depth",
                        "bits per channel", "largest step between neighbouring codes (L*)");
    cg::LogLogPlot time("Time against the largest step",
                        "microseconds to make and measure the ramp (median of 5 runs)",
                        "largest step (L*)");
    if (!quiet)
        std::printf("\n%5s %-7s %7s | %8s %10s | %10s\n", "bits", "coding", "steps", "visible",
                    "largest", "us/ramp");
    for (Encoding e : {Encoding::Linear, Encoding::Srgb}) {
        std::vector<double> xs, largest, micros;
        for (int bits = 4; bits <= 16; bits += 2) {
            Steps st;
            const double seconds = cg::medianSeconds(5, [&] {
                st = visibleSteps(quantizedRamp(bits, e, whiteCdM2), whiteCdM2, jnd);
            });
            const int steps = (1 << bits) - 1;
            csv.addRow({std::to_string(bits), encodingName(e), std::to_string(steps),
                        std::to_string(st.visible), cg::CsvTable::number(st.largestLstar),
                        cg::CsvTable::number(seconds * 1e6)});
            xs.push_back(bits);
            largest.push_back(st.largestLstar);
            micros.push_back(seconds * 1e6);
            if (!quiet)
                std::printf("%5d %-7s %7d | %8d %10.4f | %10.3g\n", bits, encodingName(e), steps,
                            st.visible, st.largestLstar, seconds * 1e6);
        }
        const std::string name = std::string(encodingName(e)) + " codes";
        plot.add(name, xs, largest);
        time.add(name + " (4 to 16 bits)", micros, largest);
    }
    plot.add("just noticeable", {4, 16}, {jnd, jnd}, true);
    plot.setLegendCorner(cg::Corner::TopRight);
    time.setLegendCorner(cg::Corner::TopRight);
    cg::saveStudy(out, csv, {{"study.png", plot}, {"study_time.png", time}});
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Perception: lightness, grey ramps, Mach bands, simultaneous contrast, banding "
                 "(book chapter 5)",
                 "05-perception");
    cg::CommonFlags flags;
    flags.width = 256;
    cg::addCommonFlags(app, flags, cg::kOut | cg::kWidth | cg::kWindow | cg::kStudy | cg::kQuiet);
    Stimuli s;
    double jnd = 1.0;
    CLI::Option* rampWidth =
        app.add_option("--ramp-width", s.rampWidth,
                       "Mach bands: the ramp's width in pixels (default: a quarter of --width)")
            ->check(CLI::Range(1, 4095));
    app.add_option("--dark", s.dark, "Mach bands: the dark side's relative luminance")
        ->check(CLI::Range(0.0, 1.0));
    app.add_option("--light", s.light, "Mach bands: the light side's relative luminance")
        ->check(CLI::Range(0.0, 1.0));
    app.add_option("--patch", s.patch, "Simultaneous contrast: the patches' relative luminance")
        ->check(CLI::Range(0.0, 1.0));
    app.add_option("--left-surround", s.leftSurround,
                   "Simultaneous contrast: the left surround's relative luminance")
        ->check(CLI::Range(0.0, 1.0));
    app.add_option("--right-surround", s.rightSurround,
                   "Simultaneous contrast: the right surround's relative luminance")
        ->check(CLI::Range(0.0, 1.0));
    app.add_option("--period", s.period, "Stripes: one white column in this many")
        ->check(CLI::Range(2, 64));
    app.add_option("--steps", s.steps, "ramps.png: bands per ramp")->check(CLI::Range(2, 256));
    app.add_option("--white", s.whiteCdM2, "The display's white in cd/m^2")
        ->check(CLI::Range(1.0, 10000.0));
    app.add_option("--jnd", jnd, "The just-noticeable step in L*")->check(CLI::Range(0.01, 10.0));

    return cg::runMain(app, argc, argv, [&] {
        // Bad input first, before any task runs.
        if (flags.width < 16 || flags.width > 4096 || flags.width % 2 != 0)
            throw cg::InputError("--width: an even number of pixels from 16 to 4096, not " +
                                 std::to_string(flags.width));
        s.width = flags.width;
        if (rampWidth->count() == 0) s.rampWidth = s.width / 4;
        if (s.rampWidth > s.width - 1)
            throw cg::InputError("--ramp-width: at most --width - 1 = " +
                                 std::to_string(s.width - 1) + " pixels, not " +
                                 std::to_string(s.rampWidth));
        if (s.period > s.width / 2)
            throw cg::InputError("--period: at most --width / 2 = " + std::to_string(s.width / 2) +
                                 " pixels, not " + std::to_string(s.period));
        cg::TaskSurvey tasks = surveyPerceptionTasks();
        const fs::path out(flags.out);
        fs::create_directories(out);

        if (flags.window) runWindow(s, tasks); // the pictures below use its last parameters
        for (const Picture& p : kPictures)
            tasks.attempt(p.name, [&] {
                cg::saveImage(p.make(s), (out / p.name).string());
                if (!flags.quiet) std::printf("wrote %s\n", (out / p.name).c_str());
            });
        tasks.attempt("the L* of the stimuli's greys", [&] {
            if (flags.quiet) return;
            for (double y : {double(s.dark), double(s.light), double(s.patch), 1.0 / s.period})
                std::printf("relative luminance %.4f (%.2f cd/m^2): L* %.2f\n", y,
                            y * s.whiteCdM2, lightness(y * s.whiteCdM2, s.whiteCdM2));
        });
        tasks.attempt("the banding of 8- and 10-bit ramps",
                      [&] { printBanding(s.whiteCdM2, jnd, flags.quiet); });
        if (flags.study)
            tasks.attempt("study.csv, study.png and study_time.png",
                          [&] { runStudy(out, s.whiteCdM2, jnd, flags.quiet); });
        tasks.finish(); // exit code 2 naming what is left, once the pictures are written
    });
}
