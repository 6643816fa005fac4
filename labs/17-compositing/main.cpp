// Lab 17-compositing driver (given): makes the lab's pictures through your functions, prints
// what 8-bit premultiplied storage keeps and what half-covered white over black looks like
// composited both ways, and with --study measures the error of a stack of layers by the
// format of the buffer it is composited into.
//
//   tools/labs run 17-compositing               out/17-compositing/operators.png, layers.png,
//                                               seam.png, linear_vs_encoded.png, mip.png
//   tools/labs run 17-compositing -- --mip-width 300 --mip-height 7   another pyramid
//   tools/labs run 17-compositing -- --window   linear_vs_encoded.png in a window
//   tools/labs run 17-compositing -- --study    also study.csv and study.png
#include "cg/cli.h"
#include "cg/parallel.h"
#include "cg/task_survey.h"
#include "cg/viewer.h"
#include "compositing.h"
#include "pictures.h"
#include "study.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <vector>

namespace fs = std::filesystem;
using namespace comp;

namespace {

// Calls each task once on a trivial input, so a run lists every unwritten task; the driver then
// makes what the written tasks allow and names the rest.
cg::TaskSurvey surveyCompositingTasks() {
    const Rgba p(0.5f, 0.25f, 0.0f, 0.5f);
    const cg::Image one(1, 1, 4, 0.5f);
    // clang-format off
    return cg::TaskSurvey("17-compositing", {
        {"17.1", "premultiply", [&] { premultiply(p); }},
        {"17.1", "unpremultiply", [&] { unpremultiply(p); }},
        {"17.2", "coverage", [] { coverage(disc({0.5, 0.5}, 0.5), 0, 0, 2); }},
        {"17.2", "painting a layer", [] { paintLayer(disc({0.5, 0.5}, 0.5), {1, 1, 1}, 1, 1, 1, 2); }},
        {"17.3", "over", [&] { over(p, p); }},
        {"17.4", "the Porter-Duff operators", [&] { composite(Op::Xor, p, p); }},
        {"17.5", "compositing in linear light", [&] { overInLinearLight(one, one); }},
        {"17.5", "compositing encoded values", [&] { overOnEncodedValues(one, one); }},
        {"17.6", "one MIP level", [&] { downsample(one); }},
        {"17.6", "the MIP pyramid", [&] { mipPyramid(one); }},
    });
    // clang-format on
}

// 8-bit premultiplied storage, through your premultiply and unpremultiply: an 8-bit straight
// channel value c with 8-bit alpha a is premultiplied, rounded to 8 bits, unpremultiplied and
// rounded again; how many come back as they were. A colour channel's fate depends only on c
// and a, so all 2^32 RGBA values follow from the 65536 pairs: sum over a of (survivors)^3.
void printEightBitRoundTrip() {
    const auto code = [](float v) { return int(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)); };
    long pairs = 0;
    double rgba = 0;
    for (int a = 0; a < 256; ++a) {
        long kept = 0;
        for (int c = 0; c < 256; ++c) {
            const Rgba stored = premultiply(Rgba(c / 255.0f, 0, 0, a / 255.0f));
            const Rgba back = unpremultiply(Rgba(code(stored.r) / 255.0f, 0, 0, a / 255.0f));
            kept += code(back.r) == c;
        }
        pairs += kept;
        rgba += double(kept) * kept * kept;
    }
    std::printf("8-bit premultiplied storage: %ld of the 65536 (colour, alpha) pairs come back "
                "unchanged, so %.0f of the 2^32 RGBA values (%.2f%%)\n",
                pairs, rgba, 100 * rgba / 4294967296.0);
}

// White at alpha 1/2 over opaque black, as PNG-style images (Task 17.5), composited both ways.
void printHalfWhiteOverBlack() {
    cg::Image white(1, 1, 4, 1.0f), black(1, 1, 4, 0.0f);
    white.data[3] = 0.5f;
    black.data[3] = 1.0f;
    const float linear = overInLinearLight(white, black).data[0];
    const float encoded = overOnEncodedValues(white, black).data[0];
    std::printf("white at alpha 1/2 over black, stored value: %.4f (PNG code %ld) composited in "
                "linear light, %.4f (code %ld) on the encoded values\n",
                linear, std::lround(255 * linear), encoded, std::lround(255 * encoded));
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Image compositing: premultiplied alpha, Porter-Duff, linear light, MIP maps "
                 "(book chapter 17)",
                 "17-compositing");
    cg::CommonFlags flags;
    cg::addCommonFlags(app, flags, cg::kOut | cg::kWindow | cg::kStudy | cg::kQuiet);
    int mipWidth = 97, mipHeight = 61; // pixels: not powers of two, on purpose
    app.add_option("--mip-width", mipWidth, "Width of the MIP pyramid's base, pixels")
        ->check(CLI::Range(1, 4096))
        ->capture_default_str();
    app.add_option("--mip-height", mipHeight, "Height of the MIP pyramid's base, pixels")
        ->check(CLI::Range(1, 4096))
        ->capture_default_str();

    return cg::runMain(app, argc, argv, [&] {
        cg::TaskSurvey tasks = surveyCompositingTasks();
        struct Picture {
            const char* name;
            std::function<cg::Image()> make;
            std::optional<cg::Image> image;
        };
        std::vector<Picture> pictures = {
            {"operators.png", [] { return operatorsPicture(); }, {}},
            {"layers.png", stackPicture, {}},
            {"seam.png", seamPicture, {}},
            {"linear_vs_encoded.png", linearVsEncodedPicture, {}},
            {"mip.png", [&] { return mipPicture(mipWidth, mipHeight); }, {}},
        };
        // Everything is made before anything is written.
        for (Picture& p : pictures)
            tasks.attempt(p.name, [&] { p.image = p.make(); });
        const std::optional<cg::Image>& shown = pictures[3].image;
        if (flags.window && shown) {
            cg::showWhileRendering("17-compositing: in linear light (top), on encoded values "
                                   "(bottom)",
                                   shown->width, shown->height, [&](cg::ViewerSink& sink) {
                                       sink.setTileCount(1);
                                       sink.tileDone(*shown, {0, 0, shown->width, shown->height});
                                   });
        } else if (flags.window) {
            std::printf("--window: linear_vs_encoded.png is not made yet (below: what it needs)\n");
        }
        const fs::path out(flags.out);
        for (const Picture& p : pictures) {
            if (!p.image) continue;
            cg::saveImage(*p.image, (out / p.name).string());
            if (!flags.quiet) std::printf("wrote %s\n", (out / p.name).c_str());
        }
        tasks.attempt("the 8-bit round trip", printEightBitRoundTrip);
        tasks.attempt("half-covered white over black", printHalfWhiteOverBlack);
        if (flags.study) tasks.attempt("study.csv and study.png", [&] { runStudy(out); });
        tasks.finish(); // exit code 2 naming what is left, once the pictures are written
    });
}
