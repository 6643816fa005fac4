// Lab 15-raycast-raster driver (given): renders the scene with your ray caster and with your
// rasterizer, writes both pictures and their difference, and says how far they agree.
//
//   tools/labs run 15-raycast-raster                   raycast.png, raster.png, difference.png
//   tools/labs run 15-raycast-raster -- --no-shadows   without shadow rays
//   tools/labs run 15-raycast-raster -- --scene my.json --width 640 --height 480
//   tools/labs run 15-raycast-raster -- --study        also the trade studies (study*.csv/png)
//   tools/labs run 15-raycast-raster -- --window       watch the ray caster's tiles come in
#include "renderer.h"
#include "study.h"

#include <cg/cli.h>
#include <cg/compare.h>
#include <cg/error.h>
#include <cg/image.h>
#include <cg/parallel.h>
#include <cg/task_survey.h>
#include <cg/todo.h>
#include <cg/viewer.h>
#include <cstdio>
#include <filesystem>

namespace fs = std::filesystem;
using namespace lab15;

namespace {

// Which tasks are written: the driver draws each picture whose tasks are all written (the ray
// caster's comes first, after 15.1-15.4) and names the rest.
cg::TaskSurvey surveyTasks() {
    const cg::Camera camera;
    const glm::dvec3 o(0.0), x(1, 0, 0), y(0, 1, 0);
    const std::array<ScreenVertex, 3> t = {ScreenVertex{{0, 0}, 0, 1, x},
                                           ScreenVertex{{4, 0}, 0, 1, y},
                                           ScreenVertex{{0, 4}, 0, 1, {0, 0, 1}}};
    FrameBuffers fb(4, 4);
    // clang-format off
    return cg::TaskSurvey("15-raycast-raster", {
        {"15.1", "eye rays", [&] { eyeRay(camera, 4, 4, 2, 2); }},
        {"15.2", "ray-triangle intersection", [&] { intersectTriangle(Ray<double>{o, -x}, x, y, o); }},
        {"15.3", "shading by a point light", [&] { shadePointLight({}, {}, o, y, y); }},
        {"15.4", "shadow-ray origins", [&] { shadowRayOrigin(o, y); }},
        {"15.5", "edge functions", [&] { edgeFunction({0, 0}, {1, 0}, {0, 1}); }},
        {"15.5", "the top-left rule", [&] { isTopLeft({0, 0}, {1, 0}); }},
        {"15.6", "clipping to a plane", [&] { clipToPlane({}, {0, 0, 1, 1}); }},
        {"15.7", "rasterizing a triangle", [&] { rasterizeTriangle(t, 0, fb); }},
        {"15.8", "perspective-correct weights", [&] { perspectiveCorrectWeights(t, {1, 1}); }},
    });
    // clang-format on
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("One scene, ray cast and rasterized (book chapter 15)", "15-raycast-raster");
    cg::CommonFlags flags;
    flags.width = 320;
    flags.height = 240;
    flags.scene = std::string(CG_LAB_DATA_DIR) + "/scene.json";
    cg::addCommonFlags(app, flags,
                       cg::kOut | cg::kScene | cg::kWidth | cg::kHeight | cg::kThreads |
                           cg::kWindow | cg::kStudy | cg::kQuiet);
    bool noShadows = false;
    app.add_flag("--no-shadows", noShadows, "Shade without shadow rays");
    return cg::runMain(app, argc, argv, [&] {
        const cg::Scene scene = cg::loadScene(
            flags.scene, {.orthographic = false, .pointLights = true, .glossy = true});
        cg::TaskSurvey tasks = surveyTasks();
        // Shading needs 15.3, shadows 15.2 and 15.4 too; the ray caster 15.1 and 15.2; the
        // rasterizer 15.5 to 15.8 (its shadow rays are the ray caster's).
        std::vector<std::string> shading = {"15.3"};
        if (!noShadows) shading.insert(shading.end(), {"15.2", "15.4"});
        std::vector<std::string> castNeeds = {"15.1", "15.2"},
                                 rasterNeeds = {"15.5", "15.6", "15.7", "15.8"};
        castNeeds.insert(castNeeds.end(), shading.begin(), shading.end());
        rasterNeeds.insert(rasterNeeds.end(), shading.begin(), shading.end());
        const bool castable = tasks.written(castNeeds), rasterable = tasks.written(rasterNeeds);
        const cg::ThreadLimit limit(flags.threads);
        RenderOptions o;
        o.width = flags.width;
        o.height = flags.height;
        o.shadows = !noShadows;
        o.quiet = flags.quiet;
        cg::Image cast, raster;
        if (castable && flags.window) {
            // The ray caster is the slow one: show its tiles as they finish.
            cg::showWhileRendering(
                "15-raycast-raster: ray casting", o.width, o.height, [&](cg::ViewerSink& sink) {
                    sink.setTileCount(tileCount(o));
                    RenderOptions shown = o;
                    shown.tileDone = [&](const cg::Image& image, const cg::Tile& tile) {
                        sink.tileDone(image, tile);
                    };
                    cast = renderRaycast(scene, shown);
                });
        } else if (castable) {
            cast = renderRaycast(scene, o);
        } else {
            tasks.skip("raycast.png", castNeeds);
        }
        if (rasterable)
            raster = renderRaster(scene, o);
        else
            tasks.skip("raster.png", rasterNeeds);
        const fs::path out(flags.out);
        fs::create_directories(out);
        for (auto [image, name] :
             {std::pair{&cast, "raycast.png"}, std::pair{&raster, "raster.png"}}) {
            if (image->width == 0) continue;
            cg::saveImage(*image, (out / name).string());
            std::printf("wrote %s\n", (out / name).c_str());
        }
        if (castable && rasterable) {
            // The difference as the grader draws it, and its count of pixels that differ by
            // more than 1/255 in a channel once stored in a PNG.
            cg::writeDiffImage(cast, raster, (out / "difference.png").string());
            std::printf("wrote %s\n", (out / "difference.png").c_str());
            const long differing = cg::compareImages(cast, raster).failingPixels;
            std::printf("%zu triangles, %zu lights, %dx%d: the two pictures differ by more than "
                        "1/255 in %ld of %d pixels (%.3f%%)\n",
                        scene.triangles.size(), scene.lights.size(), o.width, o.height, differing,
                        o.width * o.height, 100.0 * differing / (o.width * o.height));
        } else {
            tasks.skip("difference.png",
                       {"15.1", "15.2", "15.3", "15.4", "15.5", "15.6", "15.7", "15.8"});
        }
        tasks.finish(); // exit code 2 naming what is left, once the pictures are written
        if (flags.study) runStudies(scene, out, flags.quiet);
    });
}
