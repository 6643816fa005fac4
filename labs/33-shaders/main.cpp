// Lab 33-shaders driver (given): draws the torus with each of your shaders and writes one
// picture per shader, and a sheet of all six.
//
//   tools/labs run 33-shaders                          gouraud.png ... xtoon.png, shaders.png
//   tools/labs run 33-shaders -- --shader phong        one shader
//   tools/labs run 33-shaders -- --tessellation 6      a coarse torus: Gouraud's facets show
//   tools/labs run 33-shaders -- --window              live, with sliders
//   tools/labs run 33-shaders -- --study               Gouraud vs Phong: error and time
#include "renderer.h"
#include "study.h"

#include <algorithm>
#include <cg/cli.h>
#include <cg/error.h>
#include <cg/gl.h>
#include <cg/gl_live.h>
#include <cg/task_survey.h>
#include <cmath>
#include <cstdio>
#include <epoxy/gl.h>
#include <filesystem>
#include <imgui.h>
#include <optional>

namespace fs = std::filesystem;
using namespace lab33;

namespace {

// Six pictures side by side, three to a row, 4 pixels apart.
cg::Image sheet(const std::vector<cg::Image>& pictures) {
    const int w = pictures[0].width, h = pictures[0].height, gap = 4;
    cg::Image s(3 * w + 2 * gap, 2 * h + gap, 3);
    std::fill(s.data.begin(), s.data.end(), 1.0f);
    for (size_t k = 0; k < pictures.size(); ++k) {
        const int x0 = int(k % 3) * (w + gap), y0 = int(k / 3) * (h + gap);
        for (int y = 0; y < h; ++y)
            std::copy_n(pictures[k].pixel(0, y), size_t(w) * 3, s.pixel(x0, y0 + y));
    }
    return s;
}

struct Run {
    std::vector<Shader> shaders;
    Params params;
    int width, height;
    fs::path out;
    bool quiet;
};

// What stopped some pictures: the first shader that does not compile, and the tasks not written
// yet. main reports them once the others are drawn (exit 1, then 2: cg::runMain).
struct Problems {
    std::optional<cg::InputError> broken;
    std::optional<cg::TaskSurvey> tasks;
};

// Which tasks are written: Task 33.1 (every picture needs its matrices) and each shader's files.
cg::TaskSurvey surveyTasks() {
    std::vector<cg::TaskProbe> probes = {
        {"33.1", "the normal matrix", [] { normalMatrix(glm::mat4(1)); }},
        {"33.1", "eye to world", [] { eyeToWorld(glm::mat4(1)); }}};
    for (const ShaderInfo& s : shaderList())
        probes.push_back(
            {s.task, std::string(s.name) + " (" + s.vertex + ", " + s.fragment + ")", [&s] {
                 cg::gl::throwIfTodo(cg::gl::labShader(s.vertex));
                 cg::gl::throwIfTodo(cg::gl::labShader(s.fragment));
             }});
    return cg::TaskSurvey("33-shaders", probes);
}

// Draws and writes each picture. A shader not yet written, or one that does not compile, is
// listed and the others drawn; the sheet has a black pane for each.
Problems writePictures(Renderer& renderer, const Run& run) {
    Problems problems;
    problems.tasks = surveyTasks();
    cg::TaskSurvey& tasks = *problems.tasks;
    if (!tasks.written({"33.1"})) {
        for (Shader s : run.shaders)
            tasks.skip(std::string(info(s).name) + ".png", {"33.1"});
        if (run.shaders.size() == shaderList().size()) tasks.skip("shaders.png", {"33.1"});
        return problems;
    }
    fs::create_directories(run.out);
    const cg::gl::RenderTarget target(run.width, run.height);
    std::vector<cg::Image> pictures;
    bool all = true;
    for (Shader s : run.shaders) {
        const ShaderInfo& i = info(s);
        const std::string name = std::string(i.name) + ".png";
        bool drawn = false;
        try {
            drawn = tasks.attempt(name, [&] {
                renderer.draw(target, s, run.params);
                pictures.push_back(target.read());
            });
        } catch (const cg::InputError& e) { // a shader that does not compile: the others still
            std::fprintf(stderr, "  Task %s %s: %s\n", i.task, i.name, e.what());
            if (!problems.broken) problems.broken = e;
        }
        if (!drawn) {
            all = false;
            pictures.emplace_back(run.width, run.height, 3); // black on the sheet
            continue;
        }
        const fs::path file = run.out / name;
        cg::saveImage(pictures.back(), file.string());
        if (!run.quiet) {
            const double ms = 1e3 * frameSeconds(renderer, target, s, run.params, 5);
            std::printf("wrote %s   (%.2f ms per %dx%d frame, %s)\n", file.c_str(), ms, run.width,
                        run.height, reinterpret_cast<const char*>(glGetString(GL_RENDERER)));
        }
    }
    if (run.shaders.size() == shaderList().size()) {
        cg::saveImage(sheet(pictures), (run.out / "shaders.png").string());
        if (!run.quiet)
            std::printf("wrote %s%s\n", (run.out / "shaders.png").c_str(),
                        all ? "" : " (a black pane for each picture left out)");
    }
    return problems;
}

// The window: the chosen shader live, with its parameters on sliders.
// The lab owns the renderer, so its GL objects go before the window's context does.
cg::gl::LiveLab liveLab(std::shared_ptr<Renderer> renderer, Params& p, int& chosen,
                        std::string& problem) {
    cg::gl::LiveLab lab;
    lab.draw = [renderer, &p, &chosen, &problem](const cg::gl::RenderTarget& target,
                                                 const cg::gl::LiveInput&) {
        try {
            renderer->draw(target, shaderList()[size_t(chosen)].shader, p);
            problem.clear();
        } catch (const std::exception& e) { // not written yet, or does not compile: say so
            target.clear(glm::vec4(glm::vec3(kBackground), 1.0f));
            problem = e.what();
        }
    };
    lab.controls = [&] {
        std::vector<const char*> names;
        for (const ShaderInfo& s : shaderList())
            names.push_back(s.name);
        ImGui::Combo("shader", &chosen, names.data(), int(names.size()));
        ImGui::SliderInt("tessellation", &p.tessellation, 3, 128);
        ImGui::SliderFloat("turn", &p.yawDegrees, -180, 180, "%.0f deg");
        ImGui::SliderFloat3("light", &p.lightWorld.x, -5, 5);
        ImGui::SliderFloat("shininess", &p.shininess, 1, 400, "%.0f", ImGuiSliderFlags_Logarithmic);
        ImGui::SliderInt("bands", &p.bands, 1, 8);
        ImGui::SliderFloat("edge", &p.edge, 0, 0.8f);
        ImGui::SliderFloat("detail near", &p.detailNear, 0.5f, 6);
        ImGui::SliderFloat("detail far", &p.detailFar, 0.6f, 10);
        p.detailFar = std::max(p.detailFar, p.detailNear + 0.05f);
    };
    lab.status = [&] { return problem; };
    return lab;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Shaders: Gouraud, Phong, a mirror, toon, Gooch and XToon (book chapter 33)",
                 "33-shaders");
    cg::CommonFlags flags;
    flags.width = 256;
    flags.height = 256;
    cg::addCommonFlags(app, flags,
                       cg::kOut | cg::kWidth | cg::kHeight | cg::kWindow | cg::kStudy | cg::kQuiet);
    std::string shaderName = "all";
    app.add_option("--shader", shaderName, "gouraud, phong, envmap, toon, gooch, xtoon or all");
    Params p;
    app.add_option("--tessellation", p.tessellation, "The torus's tube has this many sides")
        ->check(CLI::Range(3, 2048));
    app.add_option("--shininess", p.shininess, "Blinn-Phong exponent")->check(CLI::Range(1.0, 1e4));
    app.add_option("--bands", p.bands, "Toon shading's lit levels")->check(CLI::Range(1, 64));
    return cg::runMain(app, argc, argv, [&] {
        Run run{{}, p, flags.width, flags.height, fs::path(flags.out), flags.quiet};
        if (shaderName == "all")
            for (const ShaderInfo& s : shaderList())
                run.shaders.push_back(s.shader);
        else
            run.shaders.push_back(shaderNamed(shaderName));
        Problems problems;
        if (flags.window) {
            int chosen = 0;
            for (size_t i = 0; i < shaderList().size(); ++i)
                if (shaderList()[i].shader ==
                    (run.shaders.size() == 1 ? run.shaders[0] : Shader::Phong))
                    chosen = int(i);
            std::string problem;
            cg::gl::runLiveWindow("33-shaders", run.width, run.height, [&] {
                auto renderer = std::make_shared<Renderer>();
                problems = writePictures(*renderer, run); // the pictures of a run without one
                return liveLab(renderer, p, chosen, problem);
            });
        } else {
            const auto context = cg::gl::Context::headless();
            Renderer renderer;
            problems = writePictures(renderer, run);
            if (flags.study) runStudy(renderer, run.params, run.out, flags.quiet);
        }
        if (problems.broken) throw *problems.broken;
        if (problems.tasks) problems.tasks->finish(); // exit code 2 naming what is left
    });
}
