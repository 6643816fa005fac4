// Lab 24-implicits driver (given): reads a field file and draws its shape three ways with your
// functions: the contour of the middle slice by marching squares, the mesh by marching cubes
// (drawn by cg/mesh.h, and written as an OBJ for another viewer), and the surface found by
// sphere tracing. With --study it measures marching cubes' area error against the grid's
// resolution and time, and sphere tracing's error against its steps.
//
// clang-format off
//   tools/labs run 24-implicits                            out/24-implicits: contour.png, mesh.png, mesh.obj, traced.png
//   tools/labs run 24-implicits -- --scene labs/24-implicits/data/torus.txt
//   tools/labs run 24-implicits -- --resolution 12         a coarse grid: see the facets
//   tools/labs run 24-implicits -- --study                 also study.csv, study.png, study_trace.csv, study_trace.png
// clang-format on
//
// Field files: one shape a line (scene.h lists them), '#' starts a comment.
#include "cg/cli.h"
#include "cg/error.h"
#include "cg/image.h"
#include "cg/plot.h"
#include "cg/task_survey.h"
#include "cg/timing.h"
#include "implicits.h"
#include "measure.h"
#include "pictures.h"
#include "scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <glm/geometric.hpp>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace implicits;

namespace {

// Calls each task once on a trivial input, so a run lists every unwritten task.
cg::TaskSurvey surveyTasks() {
    const Field3 ball = [](Vec3 p) { return glm::length(p) - 1; };
    const Grid3 cube = sampleGrid(ball, Vec3(-2), 2, 2, 2, 2);
    const Ray ray{Vec3(0, 0, 3), Vec3(0, 0, -1)};
    // clang-format off
    return cg::TaskSurvey("24-implicits", {
        {"24.1", "the edge crossing", [] { edgeCrossing(-1, 1); }},
        {"24.1", "a cell of marching squares", [] { squareSegments({-1, 1, 1, 1}, 0.5); }},
        {"24.1", "marching squares", [] {
            marchingSquares(sampleGrid([](Vec2 p) { return glm::length(p) - 1; }, Vec2(-2), 2, 2, 2)); }},
        {"24.2", "marching cubes", [&] { marchingCubes(cube); }},
        {"24.3", "the blob's falloff", [] { blobFalloff(0.5, 1); }},
        {"24.3", "the blobby field", [] { blobbyField({Blob{}}, 0.5, Vec3(0.0)); }},
        {"24.3", "the smooth union", [] { smoothUnion(0, 1, 0.5); }},
        {"24.4", "the gradient", [&] { gradient(ball, Vec3(1, 0, 0), 1e-4); }},
        {"24.4", "the surface normal", [&] { surfaceNormal(ball, Vec3(1, 0, 0), 1e-4); }},
        {"24.5", "sphere tracing", [&] { sphereTrace(ball, ray, TraceOptions{}); }},
        {"24.6", "root refinement", [&] { refineRoot(ball, ray, 1.5, 2.5, 1e-6); }},
    });
    // clang-format on
}

// ---------------------------------------------------------------- the study

// Marching cubes on the torus R = 1, r = 0.4 (area 4 pi^2 R r, volume 2 pi^2 R r^2): the
// relative errors and the median time of sampling plus marching, resolution by resolution.
void meshStudy(const fs::path& out, bool quiet) {
    const double R = 1, r = 0.4, area = 4 * M_PI * M_PI * R * r,
                 volume = 2 * M_PI * M_PI * R * r * r;
    const Field3 torus = [&](Vec3 p) { return torusField(p, Vec3(0.0), R, r); };
    cg::CsvTable csv({"cells", "spacing", "triangles", "area_error", "volume_error", "seconds"});
    std::vector<double> times, areaErrors, volumeErrors;
    if (!quiet)
        std::printf("\n%6s %9s %10s %11s %11s %10s\n", "cells", "spacing", "triangles",
                    "area error", "vol. error", "ms");
    for (int n : {8, 12, 16, 24, 32, 48, 64, 96, 128}) {
        const double side = 2 * (R + r) * 1.1, spacing = side / n;
        const Vec3 lo(-side / 2, -side / 2, -std::ceil(n * (r * 1.1) / side) * spacing);
        const int nz = int(std::lround(-2 * lo.z / spacing));
        cg::TriMesh mesh;
        const double seconds = cg::medianSeconds(n <= 64 ? 5 : 3, [&] {
            mesh = marchingCubes(sampleGrid(torus, lo, spacing, n, n, nz));
        });
        const double ea = std::fabs(meshArea(mesh) / area - 1),
                     ev = std::fabs(meshVolume(mesh) / volume - 1);
        csv.addRow({std::to_string(n), cg::CsvTable::number(spacing),
                    std::to_string(mesh.triangles.size()), cg::CsvTable::number(ea),
                    cg::CsvTable::number(ev), cg::CsvTable::number(seconds)});
        times.push_back(seconds);
        areaErrors.push_back(ea);
        volumeErrors.push_back(ev);
        if (!quiet)
            std::printf("%6d %9.4f %10zu %11.2e %11.2e %10.3f\n", n, spacing, mesh.triangles.size(),
                        ea, ev, seconds * 1e3);
    }
    cg::LogLogPlot plot("Marching cubes on a torus: error against time", "seconds (median)",
                        "relative error");
    plot.add("area", times, areaErrors);
    plot.add("volume", times, volumeErrors);
    plot.setLegendCorner(cg::Corner::TopRight);
    csv.save((out / "study.csv").string());
    plot.savePng((out / "study.png").string(), 800, 560);
    std::printf("wrote %s\nwrote %s\n", (out / "study.csv").c_str(), (out / "study.png").c_str());
}

// Sphere tracing one blob (radius 1, weight 1, threshold 1/2: a sphere of radius
// sqrt(1 - 2^(-1/3)), whose hits are known exactly) over the rays of a 64 x 64 picture, for
// minimum steps from 1e-1 down to 1e-8: the mean steps and the largest error in t of the march
// alone (tAfter) and of the march and bisection together.
void traceStudy(const fs::path& out, bool quiet) {
    const Blob blob{Vec3(0.0), 1, 1};
    const double threshold = 0.5, radius = std::sqrt(1 - std::cbrt(threshold));
    const Field3 f = [&](Vec3 p) { return blobbyField({blob}, threshold, p); };
    Scene frame;
    frame.lo = Vec3(-radius);
    frame.hi = Vec3(radius);
    const cg::Camera camera = sceneCamera(frame);
    const int size = 64;
    cg::CsvTable csv({"min_step", "march_steps", "march_error", "refined_steps", "refined_error"});
    std::vector<double> marchSteps, marchErrors, refinedSteps, refinedErrors;
    if (!quiet)
        std::printf("\n%9s %12s %12s %14s %14s\n", "min step", "march steps", "march error",
                    "+ bisection", "refined error");
    for (double eps = 1e-1; eps > 1e-8 / 2; eps /= 10) {
        TraceOptions options;
        options.lipschitz = kFalloffSlope;
        options.minStep = eps;
        long steps = 0, bisections = 0, rays = 0;
        double worstMarch = 0, worstRefined = 0;
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const Ray ray = eyeRay(camera, size, size, x, y);
                // The exact hit: |o + t d| = radius, the nearer root.
                const double b = glm::dot(ray.origin, ray.direction);
                const double disc = b * b - (glm::dot(ray.origin, ray.origin) - radius * radius);
                const March m = sphereTrace(f, ray, options);
                if (disc < 1e-6 || !m.crossed) continue; // grazing rays have no clean root
                const double exact = -b - std::sqrt(disc);
                // Bisection halves the bracket until it is no wider than kRootTolerance.
                const double width = m.tAfter - m.tBefore;
                const int n =
                    width > kRootTolerance ? int(std::ceil(std::log2(width / kRootTolerance))) : 0;
                const double t = refineRoot(f, ray, m.tBefore, m.tAfter, kRootTolerance);
                worstMarch = std::max(worstMarch, std::fabs(m.tAfter - exact));
                worstRefined = std::max(worstRefined, std::fabs(t - exact));
                steps += m.steps;
                bisections += n;
                ++rays;
            }
        const double ms = double(steps) / double(std::max(1L, rays));
        const double rs = double(steps + bisections) / double(std::max(1L, rays));
        csv.addRow({cg::CsvTable::number(eps), cg::CsvTable::number(ms),
                    cg::CsvTable::number(worstMarch), cg::CsvTable::number(rs),
                    cg::CsvTable::number(worstRefined)});
        marchSteps.push_back(ms);
        marchErrors.push_back(std::max(worstMarch, 1e-16));
        refinedSteps.push_back(rs);
        refinedErrors.push_back(std::max(worstRefined, 1e-16));
        if (!quiet)
            std::printf("%9.0e %12.1f %12.2e %14.1f %14.2e\n", eps, ms, worstMarch, rs,
                        worstRefined);
    }
    cg::LogLogPlot plot("Sphere tracing a blob: error in t against evaluations per ray",
                        "evaluations of f per ray (mean)", "largest error in t");
    plot.add("march alone (tAfter), min step 1e-1 ... 1e-8", marchSteps, marchErrors);
    plot.add("march + bisection to 1e-10", refinedSteps, refinedErrors);
    plot.setLegendCorner(cg::Corner::TopRight);
    csv.save((out / "study_trace.csv").string());
    plot.savePng((out / "study_trace.png").string(), 800, 560);
    std::printf("wrote %s\nwrote %s\n", (out / "study_trace.csv").c_str(),
                (out / "study_trace.png").c_str());
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Implicit curves and surfaces: marching squares and cubes, blobs, sphere "
                 "tracing (book chapter 24)",
                 "24-implicits");
    cg::CommonFlags flags;
    flags.width = 256;
    flags.height = 256;
    flags.scene = std::string(CG_LAB_DATA_DIR) + "/blobs.txt";
    cg::addCommonFlags(app, flags,
                       cg::kOut | cg::kScene | cg::kWidth | cg::kHeight | cg::kStudy | cg::kQuiet);
    int resolution = 24;
    app.add_option("--resolution", resolution,
                   "Grid cells along the longest side of the bounds (2 to 256)")
        ->check(CLI::Range(2, 256));

    return cg::runMain(app, argc, argv, [&] {
        const Scene scene = readScene(flags.scene); // bad input first, and alone
        cg::TaskSurvey tasks = surveyTasks();
        const fs::path out(flags.out);
        fs::create_directories(out);
        auto wrote = [&](const char* name) {
            if (!flags.quiet) std::printf("wrote %s\n", (out / name).c_str());
        };

        cg::Canvas contour(1, 1);
        if (tasks.attempt("contour.png", [&] { contour = contourPicture(scene, resolution); })) {
            contour.savePng((out / "contour.png").string(), kContourPixelsPerMm);
            wrote("contour.png");
        }
        cg::TriMesh mesh;
        if (tasks.attempt("mesh.png", [&] { mesh = marchingCubes(scene.grid(resolution)); })) {
            saveImage(meshPicture(mesh, scene, flags.width, flags.height),
                      (out / "mesh.png").string());
            wrote("mesh.png");
            saveObj(mesh, (out / "mesh.obj").string());
            wrote("mesh.obj");
            std::printf("marching cubes, %d cells along the longest side: %zu vertices, %zu "
                        "triangles, area %.6g, volume %.6g, %zu edges not shared by exactly two "
                        "triangles, Euler characteristic %ld\n",
                        resolution, mesh.positions.size(), mesh.triangles.size(), meshArea(mesh),
                        meshVolume(mesh), badEdges(mesh), eulerCharacteristic(mesh));
        }
        Traced traced;
        if (tasks.attempt("traced.png",
                          [&] { traced = tracedPicture(scene, flags.width, flags.height); })) {
            saveImage(traced.image, (out / "traced.png").string());
            wrote("traced.png");
            std::printf("sphere tracing with L = %.4g: %d of %d rays hit, %.1f steps per ray\n",
                        scene.lipschitz(), traced.hits, flags.width * flags.height,
                        traced.meanSteps);
        }
        if (flags.study) {
            tasks.attempt("study.csv and study.png", [&] { meshStudy(out, flags.quiet); });
            tasks.attempt("study_trace.csv and study_trace.png",
                          [&] { traceStudy(out, flags.quiet); });
        }
        tasks.finish();
    });
}
