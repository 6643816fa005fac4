// Lab 38-gpu-architecture driver (given): rasterizes the scene tile by tile with your binned
// rasterizer, shades it deferred (and forward, to compare), and measures texture caches and
// SIMD divergence with your layouts, cache and branch model.
//
//   tools/labs run 38-gpu-architecture                  ids.png, bins.png, shaded.png
//   tools/labs run 38-gpu-architecture -- --tile 32     other tiles (even, 2 to 512 pixels)
//   tools/labs run 38-gpu-architecture -- --scene my.txt
//   tools/labs run 38-gpu-architecture -- --study       study*.csv, study.png, study_cache.png
#include "render.h"
#include "study.h"

#include <cg/cli.h>
#include <cg/error.h>
#include <cg/image.h>
#include <cg/parallel.h>
#include <cg/task_survey.h>
#include <cstdio>
#include <filesystem>

namespace fs = std::filesystem;
using namespace gpu;

namespace {

// Calls each task once on a trivial input, so a run lists every unwritten task.
cg::TaskSurvey surveyTasks() {
    const ScreenTriangle t{
        {FixedPoint{0, 0}, FixedPoint{1024, 0}, FixedPoint{0, 1024}}, 0.5f, glm::vec3(1.0f)};
    const std::vector<TriangleSetup> none;
    // clang-format off
    return cg::TaskSurvey("38-gpu-architecture", {
        {"38.1", "triangle set-up", [&] { setupTriangle(t); }},
        {"38.2", "binning", [&] { binTriangles(none, 4, 4, 2); }},
        {"38.3", "a tile in 2x2 quads", [&] {
            Bins b; b.width = b.height = 2; b.tileSize = 2; b.tilesX = b.tilesY = 1;
            b.tiles.resize(1);
            FrameBuffers fb(2, 2);
            QuadStats s;
            rasterizeTile(b, 0, none, fb, s); }},
        {"38.4", "Morton codes", [&] { mortonCode(1, 2); }},
        {"38.4", "texel layouts", [&] { texelIndex(Layout::Linear, 0, 0, 4, 4); }},
        {"38.5", "a set-associative cache", [&] { Cache(CacheConfig{}).access(0); }},
        {"38.6", "a branch on SIMD lanes", [&] { runBranch({true}, 4, 1, 1); }},
        {"38.7", "deferred shading", [&] { int64_t n; shadeDeferred(GBuffer{}, {}, {}, n); }},
    });
    // clang-format on
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("A GPU's organization in software: binned rasterization in quads, texture "
                 "caches, divergence, deferred shading (book chapter 38)",
                 "38-gpu-architecture");
    cg::CommonFlags flags;
    flags.scene = std::string(CG_LAB_DATA_DIR) + "/scene.txt";
    cg::addCommonFlags(app, flags, cg::kOut | cg::kScene | cg::kThreads | cg::kStudy | cg::kQuiet);
    int tile = 16;
    app.add_option("--tile", tile, "Tile side in pixels (even, 2 to 512)")
        ->check(CLI::Range(2, 512))
        ->check([](const std::string& s) {
            return std::stoi(s) % 2 == 0 ? std::string() : "the tile side must be even";
        });
    return cg::runMain(app, argc, argv, [&] {
        const Scene scene = loadScene(flags.scene);
        cg::TaskSurvey tasks = surveyTasks();
        const cg::ThreadLimit limit(flags.threads);
        const fs::path out(flags.out);
        fs::create_directories(out);
        auto save = [&](const cg::Image& image, const char* name) {
            cg::saveImage(image, (out / name).string());
            if (!flags.quiet) std::printf("wrote %s\n", (out / name).c_str());
        };
        std::optional<BinnedFrame> frame;
        tasks.attempt("bins.png", [&] {
            BinnedFrame f;
            f.bins = binTriangles(setupAll(scene.triangles), scene.width, scene.height, tile);
            save(binPicture(f), "bins.png");
        });
        tasks.attempt("ids.png", [&] {
            frame = rasterizeBinned(setupAll(scene.triangles), scene.width, scene.height, tile);
            save(idPicture(*frame), "ids.png");
            const QuadStats& s = frame->stats;
            std::printf("%zu triangles, %dx%d in %d tiles of %d: %lld quads, %lld covered "
                        "lanes, %lld helper lanes (%.1f%% of the lanes that run are helpers)\n",
                        scene.triangles.size(), scene.width, scene.height,
                        int(frame->bins.tiles.size()), tile, (long long)s.quads,
                        (long long)s.covered, (long long)s.helpers,
                        s.quads ? 100.0 * double(s.helpers) / double(4 * s.quads) : 0.0);
        });
        tasks.attempt("shaded.png", [&] {
            const ShadedFrame deferred = renderDeferred(scene, tile);
            const ShadedFrame forward = renderForward(scene, tile);
            save(deferred.image, "shaded.png");
            std::printf("forward shading ran the lights %lld times, deferred %lld (%zu lights); "
                        "the pictures %s\n",
                        (long long)forward.shaded, (long long)deferred.shaded, scene.lights.size(),
                        forward.image.data == deferred.image.data ? "are identical" : "differ");
        });
        tasks.attempt("the texture cache", [&] {
            const auto walk = texelWalk(256, 256, 30.0, 16);
            const CacheConfig c{64, 64, 4};
            std::printf("a 256x256 texture turned 30 degrees through a 4 KiB 4-way cache: hit "
                        "rate %.3f linear, %.3f tiled, %.3f Morton\n",
                        hitRate(Layout::Linear, walk, 256, c), hitRate(Layout::Tiled, walk, 256, c),
                        hitRate(Layout::Morton, walk, 256, c));
        });
        tasks.attempt("divergence", [&] {
            for (int cell : {2, 16}) {
                const DivergenceStats d = runBranch(checkerBranch(256, 256, cell, 16), 32, 20, 20);
                std::printf("a branch on a checker of %d-pixel cells, 32 lanes: %.1f%% of the "
                            "lanes busy\n",
                            cell, 100.0 * d.activeFraction());
            }
        });
        tasks.finish(); // exit code 2 naming what is left, once the pictures are written
        if (flags.study) runStudies(flags.out, flags.quiet);
    });
}
