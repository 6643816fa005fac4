// Lab 16-opengl driver (given): draws the desk lamp with your OpenGL code (headless, Mesa's
// software GL) and writes lamp.png; picks the part under a pixel; opens a live window.
//
//   tools/labs run 16-opengl                                 lamp.png
//   tools/labs run 16-opengl -- --shoulder 20 --elbow 60     another pose (degrees)
//   tools/labs run 16-opengl -- --pick 160,120               prints the part under that pixel
//   tools/labs run 16-opengl -- --window                     sliders for the joints, click to pick
//                                                            (with --pick: clicked there first)
//   tools/labs run 16-opengl -- --study                      draw calls batched vs not
//   (study.csv/png)
#include "renderer.h"
#include "study.h"

#include <cg/cli.h>
#include <cg/error.h>
#include <cg/gl.h>
#include <cg/gl_live.h>
#include <cg/image.h>
#include <cg/task_survey.h>
#include <cstdio>
#include <filesystem>
#include <imgui.h>
#include <optional>

namespace fs = std::filesystem;
using namespace lab16;

namespace {

// "X,Y" to a pixel inside width x height; cg::InputError naming --pick otherwise.
glm::ivec2 parsePick(const std::string& text, int width, int height) {
    int x = 0, y = 0;
    char end = 0;
    if (std::sscanf(text.c_str(), "%d,%d%c", &x, &y, &end) != 2)
        throw cg::InputError("--pick: expected X,Y (two integers, such as 160,120), got '" + text +
                             "'");
    if (x < 0 || y < 0 || x >= width || y >= height)
        throw cg::InputError("--pick: pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                             ") is outside the " + std::to_string(width) + " x " +
                             std::to_string(height) + " picture");
    return {x, y};
}

// Which tasks are written (needs a context); the driver draws what they allow and names the rest.
cg::TaskSurvey surveyTasks() {
    const cg::gl::RenderTarget probe(1, 1, true);
    const cg::gl::Program trivial = cg::gl::Program::fromSource(
        "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n", "probe.vert",
        "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n", "probe.frag");
    // clang-format off
    return cg::TaskSurvey("16-opengl", {
        {"16.1", "buffers and a vertex array", [] { GpuMesh m = uploadMesh(unitBox()); deleteMesh(m); }},
        {"16.2", "the vertex shader", [] { cg::gl::throwIfTodo(cg::gl::labShader("shade.vert")); }},
        {"16.2", "the fragment shader", [] { cg::gl::throwIfTodo(cg::gl::labShader("shade.frag")); }},
        {"16.2", "the normal matrix", [] { normalMatrix(glm::mat4(1.0f)); }},
        {"16.3", "the depth range", [] { depthRange(deskCamera(), glm::dvec3(0.0), 1.0); }},
        {"16.3", "camera uniforms", [&] { trivial.use(); setCameraUniforms(trivial, deskCamera(), 1.0); }},
        {"16.4", "the matrix stack", [] { MatrixStack s; s.push(); s.multiply(glm::mat4(1.0f)); s.pop(); }},
        {"16.4", "the lamp's hierarchy", [] { MatrixStack s; drawLamp({}, s, [](uint32_t, const glm::mat4&) {}); }},
        {"16.5", "picking", [&] { pick(probe, 0, 0); }},
    });
    // clang-format on
}

// The tasks the lamp's picture needs: everything before picking.
const std::vector<std::string> kDrawing = {"16.1", "16.2", "16.3", "16.4"};

bool samePose(const LampPose& a, const LampPose& b) {
    return a.baseYaw == b.baseYaw && a.shoulder == b.shoulder && a.elbow == b.elbow &&
           a.head == b.head;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("A desk lamp drawn with OpenGL: buffers, shaders, a matrix stack, picking "
                 "(book chapter 16)",
                 "16-opengl");
    cg::CommonFlags flags;
    flags.width = 320;
    flags.height = 240;
    cg::addCommonFlags(app, flags,
                       cg::kOut | cg::kWidth | cg::kHeight | cg::kWindow | cg::kStudy | cg::kQuiet);
    LampPose pose;
    const auto joint = [&](const char* name, double& angle, const char* what) {
        app.add_option(name, angle, std::string(what) + " (degrees)")
            ->check(CLI::Range(-360.0, 360.0))
            ->capture_default_str();
    };
    joint("--yaw", pose.baseYaw, "The base about the vertical");
    joint("--shoulder", pose.shoulder, "The lower arm at the base");
    joint("--elbow", pose.elbow, "The upper arm at the lower arm");
    joint("--head", pose.head, "The shade at the upper arm");
    std::string pickAt;
    app.add_option("--pick", pickAt, "Print the part under pixel X,Y (row 0 at the top)");
    return cg::runMain(app, argc, argv, [&] {
        std::optional<glm::ivec2> pixel;
        if (!pickAt.empty()) pixel = parsePick(pickAt, flags.width, flags.height);
        const fs::path out(flags.out);
        Frame frame;
        uint32_t pickedId = kBackground;
        const auto save = [&](const cg::Image& colour) {
            fs::create_directories(out);
            cg::saveImage(colour, (out / "lamp.png").string());
            std::printf("wrote %s (%d x %d; yaw %g, shoulder %g, elbow %g, head %g degrees)\n",
                        (out / "lamp.png").c_str(), flags.width, flags.height, pose.baseYaw,
                        pose.shoulder, pose.elbow, pose.head);
        };
        const auto printPick = [&](uint32_t id) {
            std::printf("pick %d,%d: %s (id %u)\n", pixel->x, pixel->y, partName(id), id);
        };
        if (flags.window) {
            std::string picked = "click the picture to pick a part";
            LampPose shown = pose, saved;
            bool haveFrame = false;
            cg::gl::runLiveWindow("16-opengl: a desk lamp", flags.width, flags.height, [&] {
                // The window needs the drawing; clicks need picking too.
                cg::TaskSurvey tasks = surveyTasks();
                if (!tasks.written(kDrawing)) {
                    tasks.skip("the window", kDrawing);
                    tasks.finish();
                }
                const bool canPick = tasks.written({"16.5"});
                if (!canPick) picked = "picking needs Task 16.5 (not written yet)";
                auto renderer = std::make_shared<LampRenderer>();
                cg::gl::LiveLab lab;
                lab.draw = [&, renderer, canPick](const cg::gl::RenderTarget& target,
                                                  const cg::gl::LiveInput& input) {
                    renderer->draw(target, shown);
                    // --pick in the window is a click on the first frame.
                    std::optional<glm::ivec2> click = input.click;
                    if (!haveFrame && pixel) click = pixel;
                    if (click && canPick) {
                        const uint32_t id = pick(target, click->x, click->y);
                        picked = "picked (" + std::to_string(click->x) + ", " +
                                 std::to_string(click->y) + "): " + partName(id) + " (id " +
                                 std::to_string(id) + ")";
                    }
                    if (!haveFrame || !samePose(shown, saved)) { // the picture lamp.png gets
                        frame = {target.read(), target.readIds()};
                        saved = shown;
                        haveFrame = true;
                    }
                };
                lab.controls = [&] {
                    const auto slider = [](const char* label, double& angle, float lo, float hi) {
                        float a = float(angle);
                        if (ImGui::SliderFloat(label, &a, lo, hi, "%.0f deg")) angle = a;
                    };
                    slider("base yaw", shown.baseYaw, -180, 180);
                    slider("shoulder", shown.shoulder, -90, 90);
                    slider("elbow", shown.elbow, -150, 150);
                    slider("head", shown.head, -150, 150);
                };
                lab.status = [&] { return picked; };
                return lab;
            });
            pose = saved;
            if (pixel)
                pickedId = frame.ids[size_t(pixel->y) * size_t(flags.width) + size_t(pixel->x)];
        } else {
            const std::unique_ptr<cg::gl::Context> context = cg::gl::Context::headless();
            cg::TaskSurvey tasks = surveyTasks();
            const cg::gl::RenderTarget target(flags.width, flags.height, true);
            const bool drawn = tasks.attempt("lamp.png", [&] {
                const LampRenderer renderer;
                renderer.draw(target, pose);
                frame.colour = target.read();
            });
            if (drawn) save(frame.colour);
            if (pixel && drawn)
                tasks.attempt("the part under --pick", [&] {
                    pickedId = pick(target, pixel->x, pixel->y);
                    printPick(pickedId);
                });
            else if (pixel)
                tasks.skip("the part under --pick", kDrawing);
            if (flags.study)
                tasks.attempt("study.csv and study.png",
                              [&] { runStudy(out, flags.width, flags.height, flags.quiet); });
            tasks.finish(); // exit code 2 naming what is left, once the picture is written
            return;
        }
        save(frame.colour);
        if (pixel) printPick(pickedId);
        if (flags.study) runStudy(out, flags.width, flags.height, flags.quiet);
    });
}
