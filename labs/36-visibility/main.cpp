// Lab 36-visibility driver (given): draws a scene of opaque triangles with your depth buffer,
// with the painter's order and with a BSP tree's order, and measures z-fighting for each depth
// encoding. With --study it sweeps the near/far ratio per encoding, and the samples per pixel
// against the edges' error and the time.
//
// clang-format off
//   tools/labs run 36-visibility                    out/36-visibility/*.png and the tables
//   tools/labs run 36-visibility -- --spp 16        4 x 4 samples a pixel
//   tools/labs run 36-visibility -- --ratio 1e4     z-fighting at near/far 1e4
//   tools/labs run 36-visibility -- --scene my-scene.txt   your own triangles (the format below)
//   tools/labs run 36-visibility -- --study         also study.csv, study.png, study_depth.png
//   tools/labs run 36-visibility -- --window        z-fighting live: a near/far slider, the encodings
// clang-format on
//
// Scene files: one triangle a line, "ax ay az bx by bz cx cy cz r g b" ('#' comments), seen by
// the lab's camera (pipeline.h: sceneCamera).
#include "cg/cli.h"
#include "cg/error.h"
#include "cg/explorer.h"
#include "cg/image.h"
#include "cg/plot.h"
#include "cg/task_survey.h"
#include "cg/timing.h"
#include "pipeline.h"
#include "visibility.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace visibility;

namespace {

cg::TaskSurvey surveyVisibilityTasks() {
    const Triangle t{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, glm::vec3(0.5f), 0};
    const std::array<glm::dvec4, 3> clip = {glm::dvec4(0, 0, 0, 1), glm::dvec4(0.5, 0, 0, 1),
                                            glm::dvec4(0, 0.5, 0, 1)};
    // clang-format off
    return cg::TaskSurvey("36-visibility", {
        {"36.1", "window depth", [] { windowDepth(1, 0.5, 2); }},
        {"36.1", "depth encodings", [] { encodeDepth(Encoding::Fixed24, 0.5); }},
        {"36.1", "the depth comparison", [] { nearer(Encoding::Float32, 0.25, 0.5); }},
        {"36.2", "the rasterizer", [] {
            SampleBuffer b = clearedBuffer(2, 2, 1, Encoding::Float32, kBackground);
            rasterize({}, b);
        }},
        {"36.3", "the resolve", [] { resolve(clearedBuffer(1, 1, 1, Encoding::Float32, kBackground)); }},
        {"36.4", "frustum culling", [&] { outsideFrustum(clip); }},
        {"36.4", "backface culling", [&] { facesAway(t, {0, 0, 1}); }},
        {"36.5", "clipping to the frustum", [&] { clipToFrustum(clip); }},
        {"36.6", "the painter's order", [&] { painterOrder({t}, {0, 0, 1}, {0, 0, -1}); }},
        {"36.7", "splitting by a plane", [&] {
            Triangles f, b;
            splitTriangle(t, Plane{}, f, b);
        }},
        {"36.7", "building a BSP tree", [&] { buildBsp({t}); }},
        {"36.7", "the BSP order", [] { bspBackToFront(BspTree{}, {0, 0, 1}); }},
    });
    // clang-format on
}

// The z-fighting picture: the four encodings side by side, each at `ratio`.
cg::Image zFightPanels(double ratio, int width, int height, int n) {
    const ZFightScene s = zFightScene(ratio);
    const int w = width / 2, h = height / 2;
    cg::Image all(2 * w, 2 * h);
    for (std::size_t k = 0; k < kEncodings.size(); ++k) {
        const cg::Image one =
            picture(renderDepthBuffer(s.triangles, s.camera, w, h, n, kEncodings[k].encoding));
        const int ox = int(k % 2) * w, oy = int(k / 2) * h;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                all.setRgb(ox + x, oy + y, one.rgb(x, y));
    }
    return all;
}

const std::vector<double> kRatios = {1e2, 1e3, 1e4, 1e5, 1e6};

// The fraction of z-fighting per encoding and ratio, on a small buffer.
std::vector<std::vector<double>> zFightTable(int size) {
    std::vector<std::vector<double>> table;
    for (const EncodingInfo& e : kEncodings) {
        std::vector<double> row;
        for (double ratio : kRatios) {
            const ZFightScene s = zFightScene(ratio);
            row.push_back(zFightingFraction(
                renderDepthBuffer(s.triangles, s.camera, size, size, 1, e.encoding)));
        }
        table.push_back(row);
    }
    return table;
}

// The mean absolute difference per channel between two pictures of the same size.
double meanError(const cg::Image& a, const cg::Image& b) {
    double sum = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const glm::vec3 d = glm::abs(a.rgb(x, y) - b.rgb(x, y));
            sum += d.x + d.y + d.z;
        }
    return sum / (3.0 * a.width * a.height);
}

void runStudy(const Triangles& scene, int width, int height, const fs::path& out, bool quiet) {
    // Samples per pixel against the edges' error: each picture against one of 16 x 16 samples
    // a pixel (the edges' error: the interiors agree exactly).
    const cg::Camera camera = sceneCamera();
    const cg::Image reference =
        picture(renderDepthBuffer(scene, camera, width, height, 16, Encoding::Float32));
    cg::CsvTable csv({"samples_per_pixel", "mean_error", "seconds"});
    std::vector<double> spp, error, seconds;
    if (!quiet) std::printf("\n%8s %12s %10s\n", "samples", "mean error", "ms");
    for (int n : {1, 2, 3, 4, 6, 8}) {
        cg::Image image;
        const double s = cg::medianSeconds(5, [&] {
            image = picture(renderDepthBuffer(scene, camera, width, height, n, Encoding::Float32));
        });
        const double e = meanError(image, reference);
        spp.push_back(n * n);
        error.push_back(e);
        seconds.push_back(s);
        csv.addRow({std::to_string(n * n), cg::CsvTable::number(e), cg::CsvTable::number(s)});
        if (!quiet) std::printf("%8d %12.3g %10.3g\n", n * n, e, s * 1e3);
    }
    cg::LogLogPlot plot("Supersampling: time against the edges' error", "seconds (median of 5)",
                        "mean error per channel against 256 samples a pixel");
    plot.add("n x n samples a pixel, n = 1, 2, 3, 4, 6, 8", seconds, error);
    plot.setLegendCorner(cg::Corner::TopRight);
    csv.save((out / "study.csv").string());
    plot.savePng((out / "study.png").string(), 800, 560);

    // Depth format against error: the z-fighting fraction at each near/far ratio.
    const std::vector<std::vector<double>> table = zFightTable(96);
    cg::CsvTable depth({"encoding", "ratio", "zfighting_fraction"});
    cg::LogLogPlot depthPlot("Z-fighting: surfaces 0.1% apart", "far / near",
                             "fraction of pixels where the farther surface wins");
    for (std::size_t k = 0; k < kEncodings.size(); ++k) {
        std::vector<double> xs, ys;
        for (std::size_t r = 0; r < kRatios.size(); ++r) {
            depth.addRow({kEncodings[k].name, cg::CsvTable::number(kRatios[r]),
                          cg::CsvTable::number(table[k][r])});
            // A log plot has no 0: a fraction under 1e-4 is drawn at 1e-4.
            xs.push_back(kRatios[r]);
            ys.push_back(std::max(table[k][r], 1e-4));
        }
        depthPlot.add(kEncodings[k].what, xs, ys);
    }
    depth.save((out / "study_depth.csv").string());
    depthPlot.savePng((out / "study_depth.png").string(), 800, 560);
    for (const char* f : {"study.csv", "study.png", "study_depth.csv", "study_depth.png"})
        std::printf("wrote %s\n", (out / f).c_str());
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Visibility: depth encodings, supersampling, culling, clipping, painter's and "
                 "BSP orders (book chapter 36)",
                 "36-visibility");
    cg::CommonFlags flags;
    flags.width = 256;
    flags.height = 192;
    flags.spp = 4;
    flags.scene = std::string(CG_LAB_DATA_DIR) + "/scene.txt";
    cg::addCommonFlags(app, flags,
                       cg::kOut | cg::kScene | cg::kWidth | cg::kHeight | cg::kSpp | cg::kStudy |
                           cg::kWindow | cg::kQuiet);
    double ratio = 1e6;
    app.add_option("--ratio", ratio, "far / near of the z-fighting picture")
        ->check(CLI::Range(1.5, 1e9));
    bool noCulling = false;
    app.add_flag("--no-culling", noCulling, "Draw back faces and triangles outside the frustum");

    return cg::runMain(app, argc, argv, [&] {
        if (!std::isfinite(ratio)) // CLI11's range lets NaN through
            throw cg::InputError("--ratio " + std::to_string(ratio) +
                                 ": far / near must be a finite number");
        const int n = int(std::lround(std::sqrt(double(flags.spp))));
        if (n * n != flags.spp)
            throw cg::InputError("--spp " + std::to_string(flags.spp) +
                                 ": samples per pixel must be a square (1, 4, 9, 16, ...)");
        if (n > 16) throw cg::InputError("--spp: at most 256 samples per pixel");
        // Each sample holds a depth, a colour and an id (24 bytes): at most 2^25 of them.
        const double samples = double(flags.width) * flags.height * flags.spp;
        if (samples > 33554432.0)
            throw cg::InputError("--width " + std::to_string(flags.width) + " --height " +
                                 std::to_string(flags.height) + " --spp " +
                                 std::to_string(flags.spp) +
                                 ": too many samples for the buffer (at most 2^25)");
        const Triangles scene = readScene(flags.scene);
        cg::TaskSurvey tasks = surveyVisibilityTasks(); // after the input is checked
        const cg::Camera camera = sceneCamera();
        const Culling culling{!noCulling, !noCulling};
        const glm::dvec3 forward = viewDirection(camera);
        const fs::path out(flags.out);

        // Made first, written after: nothing is half written.
        std::vector<std::pair<std::string, cg::Image>> pictures;
        tasks.attempt("scene.png", [&] {
            pictures.push_back(
                {"scene.png", picture(renderDepthBuffer(scene, camera, flags.width, flags.height, n,
                                                        Encoding::Float32, culling))});
        });
        tasks.attempt("painter.png", [&] {
            pictures.push_back(
                {"painter.png",
                 picture(renderInOrder(painterOrder(scene, camera.position, forward), camera,
                                       flags.width, flags.height, n, culling))});
        });
        tasks.attempt("bsp.png", [&] {
            pictures.push_back(
                {"bsp.png", picture(renderInOrder(bspBackToFront(buildBsp(scene), camera.position),
                                                  camera, flags.width, flags.height, n, culling))});
        });
        tasks.attempt("zfight.png", [&] {
            pictures.push_back({"zfight.png", zFightPanels(ratio, flags.width, flags.height, n)});
        });
        // The window: the z-fighting scene in one encoding at a time, near/far on a slider; when
        // it closes, what it showed last is zfight_live.png.
        const std::vector<std::string> windowNeeds = {"36.1", "36.2", "36.3", "36.4", "36.5"};
        if (flags.window && tasks.written(windowNeeds)) {
            int shown = 1; // 24-bit fixed
            float logRatio = float(std::log10(ratio));
            double fraction = 0;
            cg::Image live;
            // Room for the controls beside the picture.
            const int wide = std::max(flags.width, 512), high = std::max(flags.height, 384);
            cg::runExplorer(
                "36-visibility: z-fighting, live (red: the farther surface wins)",
                [&] {
                    const ZFightScene s = zFightScene(std::pow(10.0, double(logRatio)));
                    const SampleBuffer b =
                        renderDepthBuffer(s.triangles, s.camera, wide, high, n,
                                          kEncodings[std::size_t(shown)].encoding);
                    fraction = zFightingFraction(b);
                    live = picture(b);
                    return live;
                },
                [&] {
                    bool changed = false;
                    for (std::size_t k = 0; k < kEncodings.size(); ++k)
                        changed |= ImGui::RadioButton(kEncodings[k].what, &shown, int(k));
                    ImGui::SetNextItemWidth(180);
                    changed |= ImGui::SliderFloat("log10 far/near", &logRatio, 1.0f, 8.0f, "%.2f");
                    ImGui::Text("the farther wins %.1f%%", fraction * 100);
                    return changed;
                });
            std::printf("the window closed on %s at far/near %.3g: zfight_live.png shows it\n",
                        kEncodings[std::size_t(shown)].what, std::pow(10.0, double(logRatio)));
            pictures.push_back({"zfight_live.png", live});
        } else if (flags.window) {
            tasks.skip("the window", windowNeeds);
        }

        fs::create_directories(out);
        for (const auto& [name, image] : pictures) {
            cg::saveImage(image, (out / name).string());
            if (!flags.quiet) std::printf("wrote %s\n", (out / name).c_str());
        }

        tasks.attempt("the culling counts", [&] {
            CullCounts k;
            (void)toScreen(scene, camera, flags.width, flags.height, culling, &k);
            std::printf("%d triangles: %d back-facing, %d outside the frustum, %d clipped away, "
                        "%d clipped; %d on the screen\n",
                        k.input, k.backfacing, k.outside, k.clippedAway, k.clipped, k.screen);
        });
        tasks.attempt("the z-fighting table", [&] {
            const std::vector<std::vector<double>> table = zFightTable(64);
            std::printf("z-fighting (surfaces %.1f%% apart): the fraction where the farther wins\n"
                        "%-16s",
                        kZFightGap * 100, "far / near");
            for (double r : kRatios)
                std::printf(" %8.0e", r);
            std::printf("\n");
            for (std::size_t k = 0; k < kEncodings.size(); ++k) {
                std::printf("%-16s", kEncodings[k].what);
                for (double f : table[k])
                    std::printf(" %8.4f", f);
                std::printf("\n");
            }
        });
        if (flags.study)
            tasks.attempt("study.csv, study.png, study_depth.csv and study_depth.png", [&] {
                runStudy(scene, flags.width / 2, flags.height / 2, out, flags.quiet);
            });
        tasks.finish();
    });
}
