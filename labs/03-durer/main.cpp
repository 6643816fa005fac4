// Lab 03-durer driver (given): reads a model, draws its perspective wireframe on graph paper,
// and optionally writes a turntable animation as numbered frames.
//
//   tools/labs run 03-durer                          the cube, out/03-durer/cube.png and .svg
//   tools/labs run 03-durer -- --model FILE          another model (data/ has a few)
//   tools/labs run 03-durer -- --frames 36           also out/03-durer/frames/cube_000.png ...
#include "cg/cli.h"
#include "cg/parallel.h"
#include "cg/progress.h"
#include "cg/task_survey.h"
#include "durer.h"

#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>

namespace fs = std::filesystem;

namespace {

// Graph paper for the picture: the unit square becomes a square of this many millimetres.
constexpr float kPaperMm = 100.0f;

cg::Canvas drawPicture(const durer::Model& model, const durer::ViewSquare& view, bool grid) {
    cg::Canvas canvas(kPaperMm, kPaperMm);
    if (grid) canvas.grid(5.0f, 2);
    durer::drawEdgeTable(model, view, canvas);
    return canvas;
}

// Calls each task once on a trivial input, so a run lists every unwritten task; the driver then
// draws what the written tasks allow and names the rest.
cg::TaskSurvey surveyDurerTasks() {
    using namespace durer;
    // clang-format off
    return cg::TaskSurvey("03-durer", {
        {"03.1", "project onto the picture plane", [] { projectToPicturePlane({0, 0, 1}); }},
        {"03.2", "view square to unit square", [] { viewSquareToUnit({0, 0}, ViewSquare{}); }},
        {"03.3", "clip to the near plane", [] { glm::vec3 a(0, 0, 1), b(0, 0, 2);
                                                clipToNearPlane(a, b); }},
        {"03.3", "draw the edge table", [] { cg::Canvas c(10, 10);
                                             drawEdgeTable(Model{}, ViewSquare{}, c); }},
        {"03.4", "read the model file", [] { std::istringstream in(
                     "nVerts: 0\nvertTable:\nnEdges: 0\nedgeTable:\n");
                                             parseModel(in, "probe"); }},
        {"03.5", "turntable frame", [] { turntableFrame(Model{}, 0, 1); }},
    });
    // clang-format on
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Dürer's perspective wireframe (book chapter 3)", "03-durer");
    cg::CommonFlags flags;
    cg::addCommonFlags(app, flags, cg::kOut | cg::kThreads | cg::kQuiet);
    std::string model = std::string(CG_LAB_DATA_DIR) + "/cube.txt";
    std::vector<float> view;
    int frames = 0;
    float pixelsPerMm = 4.0f;
    bool noGrid = false;
    app.add_option("--model", model, "Model file in the tagged format (see data/)")
        ->capture_default_str();
    app.add_option("--view", view, "View square on the plane z = 1: xmin ymin xmax ymax")
        ->expected(4);
    app.add_option("--frames", frames, "Also write a turntable animation of this many frames")
        ->check(CLI::Range(0, 3600));
    app.add_option("--ppm", pixelsPerMm, "PNG resolution in pixels per millimetre")
        ->check(CLI::Range(0.5f, 40.0f))
        ->capture_default_str();
    app.add_flag("--no-grid", noGrid, "Plain paper instead of graph paper");

    return cg::runMain(app, argc, argv, [&] {
        durer::ViewSquare square;
        if (!view.empty()) {
            square = {{view[0], view[1]}, {view[2], view[3]}};
            if (!(square.min.x < square.max.x && square.min.y < square.max.y))
                throw cg::InputError("--view: need xmin < xmax and ymin < ymax");
        }
        // Read and draw everything before writing anything: bad input leaves no files behind,
        // and is reported whatever else is unwritten.
        // The model is read before the tasks are probed, so bad input is reported first, and
        // alone, whatever the other tasks do.
        std::optional<durer::Model> early;
        try {
            early = durer::readModelFile(model);
        } catch (const cg::NotImplemented&) {
            // the parser is not written yet: the survey names it
        }
        cg::TaskSurvey tasks = surveyDurerTasks();
        const std::string stem = fs::path(model).stem().string();
        durer::Model m;
        std::optional<cg::Canvas> picture;
        const bool read = tasks.attempt(stem + ".png", [&] {
            m = early ? *early : durer::readModelFile(model);
            picture = drawPicture(m, square, !noGrid);
        });
        const fs::path out(flags.out);
        if (picture) {
            picture->savePng((out / (stem + ".png")).string(), pixelsPerMm);
            picture->saveSvg((out / (stem + ".svg")).string());
            std::printf("wrote %s (%zu vertices, %zu edges drawn as %zu segments)\n",
                        (out / (stem + ".png")).c_str(), m.vertices.size(), m.edges.size(),
                        picture->segments().size());
            std::printf("wrote %s\n", (out / (stem + ".svg")).c_str());
        }
        // The first frame is tried alone, so an unwritten turntable leaves no frames behind.
        if (frames > 0 && read &&
            tasks.attempt("the turntable frames", [&] { durer::turntableFrame(m, 0, frames); })) {
            cg::ThreadLimit limit(flags.threads);
            cg::Progress progress("turntable", frames, flags.quiet);
            const fs::path dir = out / "frames";
            cg::parallelFor(0, frames, [&](long i) {
                const durer::Model turned = durer::turntableFrame(m, int(i), frames);
                char name[64];
                std::snprintf(name, sizeof name, "%s_%03ld.png", stem.c_str(), i);
                drawPicture(turned, square, !noGrid).savePng((dir / name).string(), pixelsPerMm);
                progress.advance();
            });
            std::printf("wrote %d frames to %s/\n", frames, dir.c_str());
        } else if (frames > 0 && !read) {
            tasks.skip("the turntable frames", {"03.1", "03.2", "03.3", "03.4", "03.5"});
        }
        tasks.finish(); // exit code 2 naming what is left, once the pictures are written
    });
}
