// Lab 12-typed-geometry driver (given): draws the lab's two pictures through your typed layer.
//
//   tools/labs run 12-typed-geometry                     out/12-typed-geometry/normals.png and
//                                                        perspective.png (and .svg)
//   tools/labs run 12-typed-geometry -- --squash 3 0.4   another non-uniform scale
//   tools/labs run 12-typed-geometry -- --eye 0 4 8      the ground grid from another eye point
//
// The benchmark of the typed layer against raw GLM is its own program: build/bin/
// 12-typed-geometry-benchmark (handouts/12-typed-geometry.md, "What the types cost").
#include "cg/cli.h"
#include "cg/error.h"
#include "cg/task_survey.h"
#include "pictures.h"
#include "typed_geometry.h"

#include <cstdio>
#include <filesystem>
#include <optional>

namespace fs = std::filesystem;
using namespace typed;

namespace {

// Calls each task once on a trivial input, so a run lists every unwritten task; the driver then
// draws what the written tasks allow and names the rest.
cg::TaskSurvey surveyTypedGeometryTasks() {
    const Point3 p(1, 2, 3);
    const Vector3 v(1, 0, 0);
    return cg::TaskSurvey(
        "12-typed-geometry",
        {
            {"12.1", "point - point", [&] { (void)(p - p); }},
            {"12.1", "point + vector", [&] { (void)(p + v); }},
            {"12.1", "point - vector", [&] { (void)(p - v); }},
            {"12.2", "affine combination", [&] { affineCombination({p}, {1.0f}); }},
            {"12.3", "translation", [&] { AffineTransform3::translation(v); }},
            {"12.3", "scaling", [] { AffineTransform3::scaling(1, 1, 1); }},
            {"12.4", "transform a point", [&] { AffineTransform3()(p); }},
            {"12.4", "transform a vector", [&] { AffineTransform3()(v); }},
            {"12.4", "compose affine maps",
             [] { (void)(AffineTransform3() * AffineTransform3()); }},
            {"12.5", "transform a covector", [] { AffineTransform3()(Covector3(0, 0, 1)); }},
            {"12.5", "normalize a covector", [] { normalize(Covector3(0, 0, 1)); }},
            {"12.6", "projective map of a point", [&] { ProjectiveTransform3()(p); }},
            {"12.6", "projective map of a homogeneous point",
             [] { ProjectiveTransform3()(HomogeneousPoint3()); }},
            {"12.6", "compose projective maps",
             [] { (void)(ProjectiveTransform3() * ProjectiveTransform3()); }},
            {"12.6", "homogeneous divide", [] { homogeneousDivide(HomogeneousPoint3()); }},
            {"12.7", "frame to world",
             [&] {
                 frameToWorld({p, v, Vector3(0, 1, 0), Vector3(0, 0, 1)});
             }},
            {"12.7", "affine map from four points",
             [] {
                 const std::array<Point3, 4> q{Point3(0, 0, 0), Point3(1, 0, 0), Point3(0, 1, 0),
                                               Point3(0, 0, 1)};
                 affineFromPoints(q, q);
             }},
        });
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Points, vectors, covectors and transformations that know their types "
                 "(book chapter 12)",
                 "12-typed-geometry");
    cg::CommonFlags flags;
    cg::addCommonFlags(app, flags, cg::kOut | cg::kQuiet);
    std::vector<float> squash{1.8f, 0.6f};
    float turn = 25.0f;
    std::vector<float> eye{0.0f, 1.5f, 6.0f};
    float pixelsPerMm = 4.0f;
    app.add_option("--squash", squash, "The normals picture's scale factors along x and y")
        ->expected(2)
        ->capture_default_str();
    app.add_option("--turn", turn, "and the turn after it, in degrees")->capture_default_str();
    app.add_option("--eye", eye,
                   "The eye point of the ground-grid picture (it looks at "
                   "(0, 0.6, 0))")
        ->expected(3)
        ->capture_default_str();
    app.add_option("--ppm", pixelsPerMm, "PNG resolution in pixels per millimetre")
        ->check(CLI::Range(0.5f, 40.0f))
        ->capture_default_str();

    return cg::runMain(app, argc, argv, [&] {
        for (float s : squash)
            if (!(s != 0.0f && std::isfinite(s)))
                throw cg::InputError("--squash: the factors must be finite and non-zero");
        if (!std::isfinite(turn)) throw cg::InputError("--turn: must be a finite angle");
        const Point3 eyePoint(eye[0], eye[1], eye[2]);
        if (!(std::isfinite(eye[0]) && std::isfinite(eye[1]) && std::isfinite(eye[2])) ||
            eyePoint == Point3(0.0f, 0.6f, 0.0f) || (eye[0] == 0.0f && eye[2] == 0.0f))
            throw cg::InputError("--eye: must be finite, and not straight above the target");
        cg::TaskSurvey tasks = surveyTypedGeometryTasks();
        // Draw both before writing either: bad input leaves no files behind.
        std::optional<cg::Canvas> normals, grid;
        tasks.attempt("normals.png", [&] {
            normals = pictures::normalsPicture(pictures::defaultSquash(squash[0], squash[1], turn));
        });
        tasks.attempt("perspective.png", [&] {
            grid =
                pictures::perspectivePicture(pictures::camera(eyePoint, Point3(0.0f, 0.6f, 0.0f)));
        });
        const fs::path out(flags.out);
        auto save = [&](const std::optional<cg::Canvas>& canvas, const std::string& name) {
            if (!canvas) return;
            canvas->savePng((out / (name + ".png")).string(), pixelsPerMm);
            canvas->saveSvg((out / (name + ".svg")).string());
            std::printf("wrote %s\n", (out / (name + ".png")).c_str());
        };
        save(normals, "normals");
        save(grid, "perspective");
        tasks.finish(); // exit code 2 naming what is left, once the pictures are written
    });
}
