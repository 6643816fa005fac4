// Lab 14-approximations driver (given): prints what your buffer encodings keep and lose, then
// reads a lights file (scene.h says the format) and draws the floor and sphere of scene.h lit
// through your unified point-light model and normalized Blinn-Phong: all the lights together
// and each kind alone, plus the banding picture of a dim ramp in 8-bit, half and float. With
// --window the lights' picture follows sliders for the exponent, the spots' cone and the
// exposure; with --study it stores the scene's HDR radiance in each buffer format.
//
// clang-format off
//   tools/labs run 14-approximations                   out/14-approximations/*.png
//   tools/labs run 14-approximations -- --window       the lights, live
//   tools/labs run 14-approximations -- --smoothness 500 --exposure 4
//   tools/labs run 14-approximations -- --lights my-lights.txt   your own lights (scene.h says how)
//   tools/labs run 14-approximations -- --study        also study.csv, study*.png
// clang-format on
#include "approximations.h"
#include "cg/cli.h"
#include "cg/error.h"
#include "cg/explorer.h"
#include "cg/image.h"
#include "cg/task_survey.h"
#include "scene.h"

#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace approx;

namespace {

constexpr int kMaxSize = 2048; // --width, --height: the pictures are for looking, not printing

// Calls each task once on a trivial input, so a run lists every unwritten task.
cg::TaskSurvey surveyTasks() {
    // clang-format off
    return cg::TaskSurvey("14-approximations", {
        {"14.1", "8-bit encoding", [] { encodeUnorm8(0.5f); }},
        {"14.1", "8-bit decoding", [] { decodeUnorm8(128); }},
        {"14.2", "half encoding", [] { encodeHalf(1.0f); }},
        {"14.2", "half decoding", [] { decodeHalf(0x3c00); }},
        {"14.3", "normalized Blinn-Phong", [] { blinnPhong({}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}); }},
        {"14.4", "combining coverage", [] { combineCoverage(0.5, 0.5); }},
        {"14.4", "blending", [] { blend(Colour(1.0), 0.5, Colour(0.0)); }},
        {"14.4", "premultiplied over", [] { over({}, {}); }},
        {"14.5", "the unified point light", [] { illuminate({}, {0, 0, 0}); }},
        {"14.6", "shading", [] { shade({}, {}, {0, 0, 0}, {0, 0, 1}, {0, 0, 1}); }},
    });
    // clang-format on
}

// What each format keeps and loses, on the values the handout talks about.
// Made whole before a line is printed, so an unwritten task prints nothing half-way.
void printFormats() {
    std::string table = "value          8-bit code   half bits      half reads back\n";
    for (float v : {0.001f, 0.5f / 255, 0.5f, 1.0f, 1.5f, 3.14159265f, 65504.0f, 65519.0f, 65520.0f,
                    1e-5f, 6e-8f, 2e-8f}) {
        const std::uint16_t h = encodeHalf(v);
        char line[120];
        std::snprintf(line, sizeof line, "%-14.9g %-12d 0x%04x         %.9g\n", double(v),
                      int(encodeUnorm8(v)), unsigned(h), double(decodeHalf(h)));
        table += line;
    }
    std::fputs(table.c_str(), stdout);
}

// The lights of one kind, or all of them.
std::vector<PointLight> ofKind(const std::vector<PointLight>& lights, LightKind kind) {
    std::vector<PointLight> some;
    for (const PointLight& l : lights)
        if (kindOf(l) == kind) some.push_back(l);
    return some;
}

// The spots with another cone, for the window's slider (degrees).
std::vector<PointLight> withCone(std::vector<PointLight> lights, double degrees) {
    for (PointLight& l : lights)
        if (kindOf(l) == LightKind::Spot) l.halfAngleDegrees = degrees;
    return lights;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Standard approximations: buffer formats, normalized Blinn-Phong, coverage, "
                 "the unified point light (book chapter 14)",
                 "14-approximations");
    cg::CommonFlags flags;
    flags.width = 160;
    flags.height = 120;
    cg::addCommonFlags(app, flags,
                       cg::kOut | cg::kWidth | cg::kHeight | cg::kWindow | cg::kStudy | cg::kQuiet);
    app.get_option("--width")->check(CLI::Range(1, kMaxSize));
    app.get_option("--height")->check(CLI::Range(1, kMaxSize));
    std::string lightsFile = std::string(CG_LAB_DATA_DIR) + "/lights.txt";
    double smoothness = 64, exposure = 1;
    app.add_option("--lights", lightsFile, "Lights file (scene.h: omni, spot, directional lines)");
    app.add_option("--smoothness", smoothness, "The sphere's Blinn-Phong exponent s")
        ->check(CLI::Range(0.0, 10000.0))
        ->capture_default_str();
    app.add_option("--exposure", exposure, "The pictures' radiance times this")
        ->check(CLI::Range(1.0 / 1024, 1024.0))
        ->capture_default_str();

    return cg::runMain(app, argc, argv, [&] {
        const std::vector<PointLight> lights = readLightsFile(lightsFile);
        cg::TaskSurvey tasks = surveyTasks();
        if (!flags.quiet) tasks.attempt("the table of formats", printFormats);

        const Scene scene = lightScene(smoothness);
        const SceneView view = viewScene(scene, flags.width, flags.height);
        struct Picture {
            std::string name;
            cg::Image image;
        };
        std::vector<Picture> pictures;
        auto make = [&](const std::string& name, const std::vector<PointLight>& some) {
            cg::Image image;
            if (tasks.attempt(
                    name, [&] { image = renderLights(scene, view, some, exposure, flags.quiet); }))
                pictures.push_back({name, image});
        };
        make("lights.png", lights);
        for (LightKind kind : {LightKind::Omni, LightKind::Spot, LightKind::Directional}) {
            const std::vector<PointLight> some = ofKind(lights, kind);
            if (!some.empty()) make(std::string(kindName(kind)) + ".png", some);
        }
        {
            cg::Image image;
            if (tasks.attempt("banding.png", [&] { image = bandingPicture(256, 96); }))
                pictures.push_back({"banding.png", image});
        }

        if (flags.window && tasks.written({"14.3", "14.5", "14.6"})) {
            float s = float(smoothness), cone = 18, stops = float(std::log2(exposure));
            for (const PointLight& l : lights)
                if (kindOf(l) == LightKind::Spot) cone = float(l.halfAngleDegrees);
            const float firstCone = cone;
            bool show[3] = {true, true, true};
            cg::runExplorer(
                "14-approximations: lights.png, live",
                [&] {
                    Scene live = scene;
                    live.sphere.smoothness = s;
                    std::vector<PointLight> on;
                    for (const PointLight& l : cone == firstCone ? lights : withCone(lights, cone))
                        if (show[int(kindOf(l))]) on.push_back(l);
                    return renderLights(live, view, on, std::exp2(double(stops)));
                },
                [&] {
                    bool changed = false;
                    for (int k = 0; k < 3; ++k) {
                        if (k > 0) ImGui::SameLine();
                        changed |= ImGui::Checkbox(kindName(LightKind(k)), &show[k]);
                    }
                    ImGui::SetNextItemWidth(160);
                    changed |= ImGui::SliderFloat("s", &s, 0.0f, 10000.0f, "%.3g",
                                                  ImGuiSliderFlags_Logarithmic);
                    ImGui::SetNextItemWidth(160);
                    changed |=
                        ImGui::SliderFloat("spot half-angle", &cone, 1.0f, 90.0f, "%.3g deg");
                    ImGui::SetNextItemWidth(160);
                    changed |=
                        ImGui::SliderFloat("exposure (stops)", &stops, -10.0f, 10.0f, "%.2g");
                    return changed;
                });
        } else if (flags.window) {
            tasks.skip("the window", {"14.3", "14.5", "14.6"});
        }

        const fs::path out(flags.out);
        fs::create_directories(out);
        for (const Picture& p : pictures) {
            cg::saveImage(p.image, (out / p.name).string());
            if (!flags.quiet) std::printf("wrote %s\n", (out / p.name).c_str());
        }
        if (flags.study)
            tasks.attempt("study.csv and study*.png", [&] {
                runStudy(scene, lights, flags.width, flags.height, out.string(), flags.quiet);
            });
        tasks.finish(); // exit code 2 naming what is left, once the pictures are written
    });
}
