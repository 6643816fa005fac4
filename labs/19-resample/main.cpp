// Lab 19-resample driver (given): draws your weights as a matrix, enlarges a test card by each
// kernel and shrinks a zone plate by each, through your resize, measures the aliasing the shrink
// leaves, and resizes a picture of yours (or the test card) by --factor. With --study it holds
// every kernel against the ideal band-limited answer and times it.
//
// clang-format off
//   tools/labs run 19-resample                    out/19-resample/*.png: four pictures
//   tools/labs run 19-resample -- --input photo.png --factor 0.3 --filter lanczos3
//   tools/labs run 19-resample -- --window --factor 6   resized.png in a window
//   tools/labs run 19-resample -- --study         also study.csv, study.png, study_enlarge.png
// clang-format on
#include "cg/cli.h"
#include "cg/error.h"
#include "cg/image.h"
#include "cg/parallel.h"
#include "cg/task_survey.h"
#include "cg/viewer.h"
#include "pictures.h"
#include "resample.h"
#include "study.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace resample;

namespace {

constexpr long kMaxSide = 4096; // pixels, each side of the resized picture

// Calls each task once on a trivial input, so a run lists every unwritten task; the driver then
// makes what the written tasks allow and names the rest.
cg::TaskSurvey surveyResampleTasks() {
    const cg::Kernel tent{cg::Filter::Tent};
    // clang-format off
    return cg::TaskSurvey("19-resample", {
        {"19.1", "pixel centres", [] { sourcePosition(0, 2, 1); }},
        {"19.2", "the kernel's scale", [] { kernelScale(2, 1); }},
        {"19.3", "normalized weights", [&] { weightsFor(tent, 0, 2, 1); }},
        {"19.4", "1D resampling", [&] { resample1D({1.0, 2.0}, 1, tent, cg::Border::Clamp); }},
        {"19.5", "separable resizing", [&] { resize(cg::Grid(2, 2), 1, 1, tent, cg::Border::Clamp); }},
    });
    // clang-format on
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Enlarging and shrinking images (book chapter 19)", "19-resample");
    cg::CommonFlags flags;
    cg::addCommonFlags(app, flags, cg::kOut | cg::kWindow | cg::kStudy | cg::kQuiet);
    std::string input, filterName = "mitchell", borderName = "clamp";
    double factor = 3.0;
    std::vector<std::string> filters, borders;
    for (cg::Filter f : cg::kFilters)
        filters.push_back(cg::Kernel{f}.name());
    for (cg::Border b : cg::kBorders)
        borders.push_back(cg::borderName(b));
    app.add_option("--input", input,
                   "A picture to resize (PNG, JPEG or EXR); the test card if none");
    app.add_option("--factor", factor, "resized.png's size over the input's")
        ->check(CLI::Range(0.001, 64.0))
        ->capture_default_str();
    app.add_option("--filter", filterName, "The kernel of resized.png")
        ->check(CLI::IsMember(filters))
        ->capture_default_str();
    app.add_option("--border", borderName, "What lies beyond the input's edges, for resized.png")
        ->check(CLI::IsMember(borders))
        ->capture_default_str();

    return cg::runMain(app, argc, argv, [&] {
        cg::TaskSurvey tasks = surveyResampleTasks();
        // Bad input first, before anything runs.
        cg::Image picture;
        if (input.empty()) {
            const cg::Grid card = testCard(64);
            picture = cg::toImage(card);
        } else {
            picture = cg::loadImage(input);
        }
        const std::string source = input.empty() ? "the test card" : input;
        const long width = std::lround(picture.width * factor);
        const long height = std::lround(picture.height * factor);
        if (width > kMaxSide || height > kMaxSide)
            throw cg::InputError("--factor " + std::to_string(factor) + ": " + source + " (" +
                                 std::to_string(picture.width) + " x " +
                                 std::to_string(picture.height) + ") would become " +
                                 std::to_string(width) + " x " + std::to_string(height) +
                                 ", more than " + std::to_string(kMaxSide) + " a side");
        const int newWidth = int(std::max(1L, width)), newHeight = int(std::max(1L, height));
        const cg::Kernel chosen = cg::kernelNamed(filterName);
        const cg::Border border = cg::parseBorder(borderName);

        std::optional<cg::Image> weights, enlarged, shrunk, resized;
        tasks.attempt("weights.png", [&] { weights = cg::toImage(weightsPicture()); });
        tasks.attempt("enlarged.png", [&] { enlarged = cg::toImage(enlargedPicture()); });
        tasks.attempt("shrunk.png", [&] { shrunk = cg::toImage(shrunkPicture()); });
        tasks.attempt("resized.png",
                      [&] { resized = resizeImage(picture, newWidth, newHeight, chosen, border); });
        if (flags.window && resized) {
            cg::showWhileRendering(
                "19-resample: " + source + " resized by " + filterName, resized->width,
                resized->height, [&](cg::ViewerSink& sink) {
                    sink.setTileCount(1);
                    sink.tileDone(*resized, cg::Tile{0, 0, resized->width, resized->height});
                });
        } else if (flags.window) {
            tasks.skip("the window", {"19.1", "19.2", "19.3", "19.5"});
        }
        const fs::path out(flags.out);
        fs::create_directories(out);
        for (auto [name, image] :
             {std::pair{"weights.png", &weights}, std::pair{"enlarged.png", &enlarged},
              std::pair{"shrunk.png", &shrunk}, std::pair{"resized.png", &resized}}) {
            if (!*image) continue;
            cg::saveImage(**image, (out / name).string());
            if (!flags.quiet) std::printf("wrote %s\n", (out / name).c_str());
        }
        if (resized)
            std::printf("%s, %d x %d, resized by %g with %s (%s border): %d x %d\n", source.c_str(),
                        picture.width, picture.height, factor, filterName.c_str(),
                        borderName.c_str(), newWidth, newHeight);
        tasks.attempt("the aliasing of each shrink", [&] {
            const cg::Grid plate = sampledPlate(inputPlate(128, kShrink));
            std::vector<cg::AliasingMeasure> measures; // all measured before any is printed
            for (cg::Filter f : pictureFilters())
                measures.push_back(cg::measureAliasing(
                    resize(plate, 128, 128, cg::Kernel{f}, cg::Border::Clamp), outputPlate(128)));
            std::printf("a %d x %d zone plate shrunk by %d to 128 x 128 (1 cycle per output pixel "
                        "at the edges; aliased: energy beyond the Nyquist radius, point sampling "
                        "= 1; passband: energy kept below half Nyquist, 1 is all):\n",
                        128 * kShrink, 128 * kShrink, kShrink);
            for (size_t i = 0; i < measures.size(); ++i)
                std::printf("  %-9s aliased %.4f, passband %.4f\n",
                            cg::Kernel{pictureFilters()[i]}.name(), measures[i].aliased,
                            measures[i].passband);
        });
        if (flags.study)
            tasks.attempt("study.csv, study.png and study_enlarge.png",
                          [&] { runStudy(out, flags.quiet); });
        tasks.finish(); // exit code 2 naming what is left, once the pictures are written
    });
}
