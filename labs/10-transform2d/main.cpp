// Lab 10-transform2d driver (given): draws the lamp (a scene graph of frames, windowed onto the
// paper) and an ellipse with its normals, then shows what float does to a 1e8 translation.
//
//   tools/labs run 10-transform2d                         out/10-transform2d/lamp.png, normals.png
//   tools/labs run 10-transform2d -- --base 20 --arm -60 --head 30   other joint angles (degrees)
#include "cg/cli.h"
#include "cg/task_survey.h"
#include "transform2d.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <glm/gtc/matrix_inverse.hpp>
#include <optional>

namespace fs = std::filesystem;
using namespace xf;

namespace {

constexpr float kPixelsPerMm = 4.0f;

// Calls each task once on a trivial input, so a run lists every unwritten task; the driver then
// draws what the written tasks allow and names the rest.
cg::TaskSurvey surveyTransformTasks() {
    // clang-format off
    return cg::TaskSurvey("10-transform2d", {
        {"10.1", "translation", [] { translation({1, 2}); }},
        {"10.1", "rotation", [] { rotation(1); }},
        {"10.1", "scaling", [] { scaling({1, 2}); }},
        {"10.1", "shear", [] { shearX(1); }},
        {"10.2", "windowing transform", [] { windowing({{0, 0}, {1, 1}}, {{0, 0}, {2, 2}}); }},
        {"10.3", "composition", [] { compose({}); }},
        {"10.3", "affine inverse", [] { inverseAffine(Mat3(1.0)); }},
        {"10.4", "2x2 SVD", [] { svd(Mat2(1.0)); }},
        {"10.4", "pseudoinverse", [] { pseudoinverse(Mat2(1.0)); }},
        {"10.5", "frame to parent", [] { frameToParent(Frame{}); }},
        {"10.5", "parent to frame", [] { parentToFrame(Frame{}); }},
        {"10.6", "normals", [] { transformNormal(Mat3(1.0), {1, 0}); }},
    });
    // clang-format on
}

// The point (1e8 + 0.5, 0.25) there and back through T(1e8, -1e8) R(0.3), in double with your
// matrices and in float with GLM's: the error of each round trip.
void showFloatFailure() {
    const Mat3 m = translation({1e8, -1e8}) * rotation(0.3);
    const Vec2 p(1e8 + 0.5, 0.25);
    const double errD = glm::distance(applyToPoint(inverseAffine(m), applyToPoint(m, p)), p);
    const glm::mat3 mf(m);
    const glm::vec3 back = glm::inverse(mf) * (mf * glm::vec3(glm::vec2(p), 1));
    const double errF = glm::distance(glm::dvec2(back.x, back.y), p);
    std::printf("round trip of (1e8 + 0.5, 0.25) through T(1e8, -1e8) R(0.3): double error %.3g, "
                "float error %.3g\n",
                errD, errF);
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Transformations in two dimensions (book chapter 10)", "10-transform2d");
    cg::CommonFlags flags;
    cg::addCommonFlags(app, flags, cg::kOut | cg::kQuiet);
    double base = 25, arm = -70, head = 40; // degrees
    app.add_option("--base", base, "The lamp's base joint, degrees")
        ->check(CLI::Range(-360.0, 360.0));
    app.add_option("--arm", arm, "The lamp's elbow, degrees")->check(CLI::Range(-360.0, 360.0));
    app.add_option("--head", head, "The lamp's head joint, degrees")
        ->check(CLI::Range(-360.0, 360.0));

    return cg::runMain(app, argc, argv, [&] {
        cg::TaskSurvey tasks = surveyTransformTasks();
        const double k = M_PI / 180;
        std::optional<cg::Canvas> lamp, normals;
        tasks.attempt("lamp.png", [&] {
            cg::Canvas c(80, 60);
            drawScene(makeLampScene(base * k, arm * k, head * k), {{-4, -3}, {4, 3}}, c);
            lamp = c;
        });
        tasks.attempt("normals.png", [&] {
            cg::Canvas c(80, 60);
            drawNormals(translation({0.3, 0}) * rotation(0.5) * scaling({2.5, 1}), 24,
                        {{-4, -3}, {4, 3}}, c);
            normals = c;
        });
        const fs::path out(flags.out);
        for (auto [canvas, name] :
             {std::pair{&lamp, "lamp.png"}, std::pair{&normals, "normals.png"}}) {
            if (!*canvas) continue;
            (*canvas)->savePng((out / name).string(), kPixelsPerMm);
            if (!flags.quiet) std::printf("wrote %s\n", (out / name).c_str());
        }
        tasks.attempt("the float round trip", showFloatFailure);
        tasks.finish(); // exit code 2 naming what is left, once the pictures are written
    });
}
