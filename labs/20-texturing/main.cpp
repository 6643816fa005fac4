// Lab 20-texturing driver (given): draws a checkerboard plane receding to the horizon through
// your nearest, bilinear and trilinear lookups, a zone-plate texture shrunk by each and the
// aliasing each lets through, and a sphere with your noise, bump map and environment map; prints
// your Perlin noise at two published points. With --study it measures aliasing and time by filter.
//
// clang-format off
//   tools/labs run 20-texturing                    out/20-texturing/*.png: four pictures
//   tools/labs run 20-texturing -- --filter bilinear --footprint 2 --width 512
//   tools/labs run 20-texturing -- --texture my.png       board.png with your own texture
//   tools/labs run 20-texturing -- --window        board.png live: pick the filter, scale the footprint
//   tools/labs run 20-texturing -- --study         also study.csv, study.png
// clang-format on
//
// Texture files: a PNG, JPEG or EXR of 1 to 4096 texels a side; its luminance is the texture.
#include "cg/cli.h"
#include "cg/error.h"
#include "cg/explorer.h"
#include "cg/image.h"
#include "cg/parallel.h"
#include "cg/task_survey.h"
#include "pictures.h"
#include "study.h"
#include "texture.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <imgui.h>
#include <optional>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace texturing;

namespace {

constexpr int kMaxTexels = 4096;
constexpr int kWindowWidth = 640; // the window's board.png, at least

// Calls each task once on a trivial input, so a run lists every unwritten task; the driver then
// makes what the written tasks allow and names the rest.
cg::TaskSurvey surveyTexturingTasks() {
    const cg::Grid one(1, 1, 0.5);
    // clang-format off
    return cg::TaskSurvey("20-texturing", {
        {"20.1", "texel spans", [] { texelSpan(0.5f, 4); }},
        {"20.1", "nearest lookup", [&] { nearest(one, {0.5f, 0.5f}, Border::Wrap); }},
        {"20.2", "bilinear lookup", [&] { bilinear(one, {0.5f, 0.5f}, Border::Wrap); }},
        {"20.3", "the MIP pyramid", [&] { mipPyramid(one); }},
        {"20.4", "MIP levels", [&] { mipLevels({one}, Derivatives{}); }},
        {"20.4", "trilinear lookup", [&] { trilinear({one}, {0.5f, 0.5f}, Derivatives{}, Border::Wrap); }},
        {"20.5", "tangent frames", [] { tangentFrame({glm::dvec3(0), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0)}, {glm::dvec2(0), glm::dvec2(1, 0), glm::dvec2(0, 1)}, {0, 0, 1}); }},
        {"20.5", "bump mapping", [] { bumpedNormal(TangentFrame{}, 0, 0); }},
        {"20.6", "reflection", [] { reflectDirection({0, 0, -1}, {0, 0, 1}); }},
        {"20.6", "latitude-longitude", [] { latLong({0, 0, -1}); }},
        {"20.7", "Perlin noise", [] { perlinNoise({0.5, 0.5, 0.5}); }},
    });
    // clang-format on
}

// A texture file's luminance (Rec. 709 weights of its linear RGB); cg::InputError naming it.
cg::Grid readTexture(const std::string& path) {
    const cg::Image image = cg::loadImage(path);
    if (image.width < 1 || image.height < 1 || image.width > kMaxTexels ||
        image.height > kMaxTexels)
        throw cg::InputError(path + ": a texture must be 1 to " + std::to_string(kMaxTexels) +
                             " texels a side, not " + std::to_string(image.width) + " x " +
                             std::to_string(image.height));
    cg::Grid g(image.width, image.height);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const glm::vec3 c = image.rgb(x, y);
            g.at(x, y) = 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
        }
    return g;
}

Filter parseFilter(const std::string& name) {
    for (Filter f : {Filter::Nearest, Filter::Bilinear, Filter::Trilinear})
        if (name == filterName(f)) return f;
    throw cg::InputError("--filter " + name + ": one of nearest, bilinear, trilinear");
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Texture lookup, MIP maps, bump and environment maps, Perlin noise (chapter 20)",
                 "20-texturing");
    cg::CommonFlags flags;
    cg::addCommonFlags(app, flags, cg::kOut | cg::kWindow | cg::kStudy | cg::kQuiet);
    std::string textureFile, filter = "trilinear";
    double footprint = 1.0;
    int width = 256;
    app.add_option("--texture", textureFile, "board.png's texture: a PNG, JPEG or EXR");
    app.add_option("--filter", filter, "board.png's lookup")
        ->check(CLI::IsMember({"nearest", "bilinear", "trilinear"}))
        ->capture_default_str();
    app.add_option("--footprint", footprint, "board.png's footprint scale (1 is right)")
        ->check(CLI::Range(0.125, 16.0))
        ->capture_default_str();
    app.add_option("--width", width,
                   "board.png's width, pixels (its height is half; with --window at least 640)")
        ->check(CLI::Range(16, 2048))
        ->capture_default_str();

    return cg::runMain(app, argc, argv, [&] {
        cg::TaskSurvey tasks = surveyTexturingTasks();
        // Bad input first, before anything runs.
        const cg::Grid boardTexture =
            textureFile.empty() ? checkerboard() : readTexture(textureFile);
        const Filter chosen = parseFilter(filter);

        struct Picture {
            const char* name;
            std::function<cg::Grid()> make;
            std::optional<cg::Grid> grid;
        };
        std::vector<Picture> pictures = {
            {"plane.png", planePanels, {}},
            {"zoneplate.png", zonePlatePanels, {}},
            {"surfaces.png", surfacePanels, {}},
            {"board.png",
             [&] {
                 return planePicture(mipPyramid(boardTexture), chosen, width, width / 2, footprint);
             },
             {}},
        };
        for (Picture& p : pictures) // everything is made before anything is written
            tasks.attempt(p.name, [&] { p.grid = p.make(); });
        std::optional<cg::Grid>& board = pictures[3].grid;
        if (flags.window && board) {
            // The board live: the filters whose tasks are written, and the footprint's scale.
            const Pyramid pyramid = mipPyramid(boardTexture);
            std::vector<Filter> written;
            for (Filter f : {Filter::Nearest, Filter::Bilinear, Filter::Trilinear})
                try {
                    (void)planePicture(pyramid, f, 8, 4, 1.0);
                    written.push_back(f);
                } catch (const cg::NotImplemented&) {
                }
            int shown = int(chosen);
            float scale = float(footprint);
            const int wide = std::max(width, kWindowWidth); // room for the controls beside it
            if (wide != width && !flags.quiet)
                std::printf("--window: board.png at %d pixels wide, for the controls\n", wide);
            cg::runExplorer(
                "20-texturing: board.png, live",
                [&] {
                    board = planePicture(pyramid, Filter(shown), wide, wide / 2, scale);
                    return cg::toImage(*board);
                },
                [&] {
                    bool changed = false;
                    for (std::size_t k = 0; k < written.size(); ++k) {
                        if (k > 0) ImGui::SameLine();
                        changed |=
                            ImGui::RadioButton(filterName(written[k]), &shown, int(written[k]));
                    }
                    ImGui::SetNextItemWidth(160);
                    changed |= ImGui::SliderFloat("footprint (1: as derived)", &scale, 0.125f,
                                                  16.0f, "x%.3g", ImGuiSliderFlags_Logarithmic);
                    return changed;
                });
            std::printf("the window closed on %s lookups, footprint x%.3g: board.png shows them\n",
                        filterName(Filter(shown)), double(scale));
        } else if (flags.window) {
            tasks.skip("the window", {"20.1", "20.2", "20.3", "20.4"});
        }
        const fs::path out(flags.out);
        fs::create_directories(out);
        for (const Picture& p : pictures) {
            if (!p.grid) continue;
            cg::saveImage(cg::toImage(*p.grid), (out / p.name).string());
            if (!flags.quiet) std::printf("wrote %s\n", (out / p.name).c_str());
        }
        tasks.attempt("the aliasing of each zone plate", [&] {
            const Pyramid plate = mipPyramid(zonePlateTexture());
            const cg::ZonePlate seen{kPlateSize, 1.0};
            std::printf("the %d-texel zone plate shrunk to %d pixels (aliased: energy beyond the "
                        "Nyquist radius, point sampling = 1; passband: energy kept below half "
                        "Nyquist, 1 is all):\n",
                        kPlateTexels, kPlateSize);
            for (Filter f : {Filter::Nearest, Filter::Bilinear, Filter::Trilinear}) {
                const cg::AliasingMeasure a = cg::measureAliasing(shrunkPlate(plate, f), seen);
                std::printf("  %-10s aliased %.4f, passband %.4f\n", filterName(f), a.aliased,
                            a.passband);
            }
        });
        tasks.attempt("Perlin noise at two published points", [] {
            std::printf("Perlin noise (3.14, 42, 7) = %.17g (his reference code: "
                        "0.13691995878400012); (-4.2, 10, 6) = %.17g (0.14208000000000043)\n",
                        perlinNoise({3.14, 42, 7}), perlinNoise({-4.2, 10, 6}));
        });
        if (flags.study)
            tasks.attempt("study.csv and study.png", [&] { runStudy(out, flags.quiet); });
        tasks.finish(); // exit code 2 naming what is left, once the pictures are written
    });
}
