// Lab 18-sampling driver (given): filters a test card with your convolution in each border mode
// and through each kernel, samples a zone plate with and without prefilters through your
// prefilterAndSample and measures its aliasing, checks your DFT of a box against the sinc, and
// prints the spectrum of a signal file. With --study it measures aliasing, blur and time by the
// prefilter's kind and width.
//
// clang-format off
//   tools/labs run 18-sampling                    out/18-sampling/*.png: four pictures
//   tools/labs run 18-sampling -- --filter mitchell --scale 1.5 --supersamples 7
//   tools/labs run 18-sampling -- --signal labs/18-sampling/data/signal.txt
//   tools/labs run 18-sampling -- --window --size 384   zoneplate.png in a window
//   tools/labs run 18-sampling -- --study         also study.csv, study.png, study_time.png
// clang-format on
//
// Signal files: one sample a line (a finite number), '#' starts a comment, 1 to 4096 samples.
#include "cg/cli.h"
#include "cg/error.h"
#include "cg/parallel.h"
#include "cg/task_survey.h"
#include "cg/viewer.h"
#include "pictures.h"
#include "sampling.h"
#include "study.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace sampling;

namespace {

constexpr size_t kMaxSignal = 4096; // the DFT here is the n^2 sum: 4096 samples take ~0.2 s

// Calls each task once on a trivial input, so a run lists every unwritten task; the driver then
// makes what the written tasks allow and names the rest.
cg::TaskSurvey surveySamplingTasks() {
    const Taps one{{1.0}, 0};
    const cg::Kernel box{cg::Filter::Box};
    // clang-format off
    return cg::TaskSurvey("18-sampling", {
        {"18.1", "border modes", [] { extendIndex(-1, 4, cg::Border::Wrap); }},
        {"18.2", "1D convolution", [&] { convolve({1.0, 2.0}, one, cg::Border::Zero); }},
        {"18.3", "kernels as taps", [&] { discreteKernel(box, 1.0); }},
        {"18.4", "2D convolution", [] { convolve2D(cg::Grid(1, 1), cg::Grid(1, 1, 1.0), 0, 0, cg::Border::Zero); }},
        {"18.4", "separable filtering", [&] { filterSeparable(cg::Grid(1, 1), one, one, cg::Border::Zero); }},
        {"18.5", "the DFT", [] { dft({1.0}); }},
        {"18.5", "the inverse DFT", [] { inverseDft({1.0}); }},
        {"18.6", "reconstruction by a kernel", [&] { reconstruct({1.0}, box, cg::Border::Zero, 0.0); }},
        {"18.6", "band-limited interpolation", [] { bandLimitedInterpolate({1.0}, {0.0}); }},
        {"18.7", "prefiltered sampling", [&] { prefilterAndSample([](double, double) { return 0.0; }, 1, 1, box, 1.0, 1); }},
    });
    // clang-format on
}

// The signal file: one finite number a line; cg::InputError naming the file and line otherwise.
Signal readSignal(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw cg::InputError(path + ": cannot open the signal file");
    Signal s;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        const size_t hash = line.find('#');
        if (hash != std::string::npos) line.erase(hash);
        std::istringstream words(line);
        std::vector<std::string> w;
        for (std::string word; words >> word;)
            w.push_back(word);
        if (w.empty()) continue;
        if (w.size() != 1)
            throw cg::InputError(path, number,
                                 "expected one number a line, found " + std::to_string(w.size()) +
                                     " words");
        const double v = cg::finiteNumber(w[0], path, number);
        if (s.size() == kMaxSignal)
            throw cg::InputError(path, number,
                                 "more than " + std::to_string(kMaxSignal) + " samples");
        s.push_back(v);
    }
    if (s.empty()) throw cg::InputError(path + ": no samples (one number a line)");
    return s;
}

// A box of w = 9 samples centred on sample 0 of n = 288, wrapped: its DFT is the periodic sinc
// sin(pi k w / n) / sin(pi k / n), real, with zeros at every multiple of n / w = 32 (§18.13.2).
void printBoxSpectrum() {
    const int n = 288, w = 9;
    Spectrum box(n, 0.0);
    for (int j = -w / 2; j <= w / 2; ++j)
        box[size_t((j + n) % n)] = 1.0;
    const Spectrum X = dft(box);
    double worst = 0;
    for (int k = 0; k < n; ++k) {
        const double want =
            k == 0 ? double(w)
                   : std::sin(std::numbers::pi * k * w / n) / std::sin(std::numbers::pi * k / n);
        worst = std::max(worst, std::abs(X[size_t(k)] - want));
    }
    std::printf("the DFT of a box of %d samples in %d: X[0] = %.6g, X[32] = %.2g (a zero of the "
                "sinc); largest difference from sin(pi k w / n) / sin(pi k / n): %.2g\n",
                w, n, X[0].real(), std::abs(X[32]), worst);
}

// The signal's mean, its strongest frequency, its energy in the top bin; spectrum.csv.
void printSpectrum(const std::string& path, const Signal& s, const fs::path& out, bool quiet) {
    const Spectrum X = dft(Spectrum(s.begin(), s.end()));
    const size_t n = s.size();
    size_t strongest = 0;
    double best = -1;
    std::ofstream csv;
    const std::string tmp = (out / "spectrum.csv.part").string();
    csv.open(tmp);
    csv << "k,frequency_cycles,magnitude\n";
    for (size_t k = 0; k < n; ++k) {
        const long f = 2 * k <= n ? long(k) : long(k) - long(n);
        char row[96];
        std::snprintf(row, sizeof row, "%zu,%ld,%.17g\n", k, f, std::abs(X[k]));
        csv << row;
        if (k > 0 && 2 * k <= n && std::abs(X[k]) > best) best = std::abs(X[k]), strongest = k;
    }
    csv.close();
    if (!csv) throw cg::InputError(tmp + ": cannot write");
    fs::rename(tmp, out / "spectrum.csv");
    std::printf("%s: %zu samples, mean %.6g", path.c_str(), n, X[0].real() / double(n));
    if (n > 1)
        std::printf(", strongest frequency %zu cycles (amplitude %.6g), Nyquist bin |X[%zu]| / n "
                    "= %.2g",
                    strongest, (2 * strongest == n ? 1.0 : 2.0) * best / double(n), n / 2,
                    std::abs(X[n / 2]) / double(n));
    std::printf("\n");
    if (!quiet) std::printf("wrote %s\n", (out / "spectrum.csv").c_str());
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Sampling, convolution, the DFT and aliasing (book chapter 18)", "18-sampling");
    cg::CommonFlags flags;
    cg::addCommonFlags(app, flags, cg::kOut | cg::kWindow | cg::kStudy | cg::kQuiet);
    std::string signalFile = std::string(CG_LAB_DATA_DIR) + "/signal.txt";
    std::string filterName = "mitchell";
    double scale = 1.0;
    int supersamples = kSupersamples, size = kPlateSize;
    std::vector<std::string> names;
    for (cg::Filter f : cg::kFilters)
        names.push_back(cg::Kernel{f}.name());
    app.add_option("--signal", signalFile, "Signal file: one sample a line, # comments");
    app.add_option("--filter", filterName, "The prefilter of prefiltered.png")
        ->check(CLI::IsMember(names))
        ->capture_default_str();
    app.add_option("--scale", scale, "Its scale, in pixels")
        ->check(CLI::Range(0.125, 8.0))
        ->capture_default_str();
    app.add_option("--supersamples", supersamples, "Supersamples a pixel per axis (odd)")
        ->check(CLI::Range(1, 15))
        ->capture_default_str();
    app.add_option("--size", size, "The zone plate's size, pixels")
        ->check(CLI::Range(16, 512))
        ->capture_default_str();

    return cg::runMain(app, argc, argv, [&] {
        cg::TaskSurvey tasks = surveySamplingTasks();
        if (supersamples % 2 == 0)
            throw cg::InputError("--supersamples " + std::to_string(supersamples) +
                                 ": must be odd, so that a fine sample sits at each pixel's "
                                 "centre");
        const Signal signal = readSignal(signalFile); // bad input first, before anything runs
        const cg::Kernel chosen = cg::kernelNamed(filterName);
        const cg::ZonePlate plate{size, 1.0};

        struct Picture {
            const char* name;
            std::function<cg::Grid()> make;
            std::optional<cg::Grid> grid;
        };
        std::vector<Picture> pictures = {
            {"borders.png", bordersPicture, {}},
            {"kernels.png", kernelsPicture, {}},
            {"zoneplate.png", [&] { return zonePlatePicture(plate); }, {}},
            {"prefiltered.png",
             [&] { return prefilterAndSample(plate, size, size, chosen, scale, supersamples); },
             {}},
        };
        for (Picture& p : pictures) // everything is made before anything is written
            tasks.attempt(p.name, [&] { p.grid = p.make(); });
        const std::optional<cg::Grid>& plates = pictures[2].grid;
        if (flags.window && plates) {
            const cg::Image shown = cg::toImage(*plates);
            cg::showWhileRendering(
                "18-sampling: the zone plate point-sampled, then through the "
                "box, gaussian and lanczos3 prefilters",
                shown.width, shown.height, [&](cg::ViewerSink& sink) {
                    sink.setTileCount(1);
                    sink.tileDone(shown, cg::Tile{0, 0, shown.width, shown.height});
                });
        } else if (flags.window) {
            tasks.skip("the window", {"18.1", "18.2", "18.3", "18.4", "18.7"});
        }
        const fs::path out(flags.out);
        fs::create_directories(out);
        for (const Picture& p : pictures) {
            if (!p.grid) continue;
            cg::saveImage(cg::toImage(*p.grid), (out / p.name).string());
            if (!flags.quiet) std::printf("wrote %s\n", (out / p.name).c_str());
        }
        tasks.attempt("the aliasing of each zone plate", [&] {
            std::vector<PlatePanel> panels = platePanels();
            panels.push_back({"prefiltered.png", chosen.filter, scale, supersamples});
            std::vector<cg::AliasingMeasure> measures; // all measured before any is printed
            for (const PlatePanel& p : panels)
                measures.push_back(cg::measureAliasing(samplePlate(plate, p), plate));
            std::printf("the zone plate, %d x %d, 1 cycle per pixel at the edges (aliased: energy "
                        "beyond the Nyquist radius, point sampling = 1; passband: energy kept "
                        "below half Nyquist, 1 is all):\n",
                        size, size);
            for (size_t i = 0; i < panels.size(); ++i)
                std::printf("  %-20s %-9s scale %-5g %2d x %-2d supersamples: aliased %.4f, "
                            "passband %.4f\n",
                            panels[i].what, cg::Kernel{panels[i].filter}.name(), panels[i].scale,
                            panels[i].supersamples, panels[i].supersamples, measures[i].aliased,
                            measures[i].passband);
        });
        tasks.attempt("the box's spectrum", printBoxSpectrum);
        tasks.attempt("the signal's spectrum",
                      [&] { printSpectrum(signalFile, signal, out, flags.quiet); });
        if (flags.study)
            tasks.attempt("study.csv, study.png and study_time.png",
                          [&] { runStudy(out, flags.quiet); });
        tasks.finish(); // exit code 2 naming what is left, once the pictures are written
    });
}
