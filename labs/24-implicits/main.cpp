// Lab 24-implicits driver (given): reads a field file and draws its shape three ways with your
// functions: the contour of the middle slice by marching squares, the mesh by marching cubes
// (drawn by cg/mesh.h, and written as an OBJ for another viewer), and the surface found by
// sphere tracing. With --window the middle slice opens in the 2D test bed, where you drag the
// blobs' centres and set the grid and the threshold, and see marching squares follow. With
// --study it measures marching cubes' area error against the grid's
// resolution and time, and sphere tracing's error against its steps.
//
// clang-format off
//   tools/labs run 24-implicits                            out/24-implicits: contour.png, mesh.png, mesh.obj, traced.png
//   tools/labs run 24-implicits -- --scene labs/24-implicits/data/torus.txt
//   tools/labs run 24-implicits -- --resolution 12         a coarse grid: see the facets
//   tools/labs run 24-implicits -- --window                the slice live: drag the blobs; also slice.png, edited.txt
//   tools/labs run 24-implicits -- --study                 also study.csv, study.png, study_trace.csv, study_trace.png
// clang-format on
//
// Field files: one shape a line (scene.h lists them), '#' starts a comment.
#include "cg/cli.h"
#include "cg/error.h"
#include "cg/image.h"
#include "cg/plot.h"
#include "cg/task_survey.h"
#include "cg/testbed.h"
#include "cg/timing.h"
#include "implicits.h"
#include "measure.h"
#include "pictures.h"
#include "scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <imgui.h>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace implicits;

namespace {

constexpr float kWindowPixelsPerMm = 5.0f;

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
    cg::saveStudy(out, csv, {{"study.png", plot}});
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

// ---------------------------------------------------------------- the window

// The window's picture: the slice at `cells`, on paper as the scene's frame places it (its
// scale depends on the bounds alone), and each blob's centre as a red dot.
void drawWindow(cg::Canvas& c, const Scene& scene, int cells) {
    const SliceFrame frame = sliceFrame(scene, cells);
    drawSlice(c, scene, frame);
    for (const Blob& b : scene.blobs)
        c.dot(frame.paper(Vec2(b.centre)), 1.0f, {0.85f, 0.2f, 0.15f});
}

// The window's paper, fixed as it opens: the frame at the cells it opens with.
cg::TestBedOptions windowPaper(const Scene& scene, int cells) {
    const SliceFrame frame = sliceFrame(scene, cells);
    cg::TestBedOptions bed;
    bed.title = "24-implicits: drag a blob's centre, click to add a blob, right-click to delete";
    bed.widthMm = frame.widthMm();
    bed.heightMm = frame.heightMm();
    bed.pixelsPerMm = kWindowPixelsPerMm;
    return bed;
}

// The middle slice in the 2D test bed: each blob's centre is a point to drag (click to add a
// blob, right-click to delete one), and sliders set the grid's cells and the threshold. Blobs
// keep their radius, weight and height; a new one copies the last one's radius and weight, in
// the slice's plane. Returns the edited scene.
Scene sliceWindow(Scene scene, int& cells) {
    const SliceFrame frame = sliceFrame(scene, cells);
    const cg::TestBedOptions bed = windowPaper(scene, cells);
    std::vector<glm::dvec2> points, last;
    for (const Blob& b : scene.blobs)
        points.push_back(glm::dvec2(frame.paper(Vec2(b.centre))));
    last = points;
    const Blob fresh{Vec3(0.0, 0.0, frame.z),
                     0.25 * std::max(scene.hi.x - scene.lo.x, scene.hi.y - scene.lo.y), 1.0};
    // Keeps scene.blobs in step with the points: one removed, one added at the end, or moved.
    auto follow = [&](const std::vector<glm::dvec2>& now) {
        if (now.size() + 1 == last.size()) {
            std::size_t gone = 0;
            while (gone < now.size() && now[gone] == last[gone])
                ++gone;
            scene.blobs.erase(scene.blobs.begin() + long(gone));
        } else if (now.size() == last.size() + 1) {
            Blob b = scene.blobs.empty() ? fresh : scene.blobs.back();
            b.centre.z = frame.z;
            scene.blobs.push_back(b);
        }
        for (std::size_t i = 0; i < now.size() && i < scene.blobs.size(); ++i) {
            const Vec2 p = frame.world(now[i]);
            scene.blobs[i].centre.x = p.x;
            scene.blobs[i].centre.y = p.y;
        }
        last = now;
    };
    float threshold = float(scene.threshold);
    cg::runTestBed(
        bed, points,
        [&](cg::Canvas& c, const std::vector<glm::dvec2>& now) {
            follow(now);
            drawWindow(c, scene, cells);
        },
        [&] {
            bool changed = ImGui::SliderInt("cells", &cells, 2, 96);
            if (ImGui::SliderFloat("threshold", &threshold, 0.05f, 1.5f)) {
                scene.threshold = threshold;
                changed = true;
            }
            ImGui::Text("%zu blobs; blue dots: lattice points inside", scene.blobs.size());
            return changed;
        });
    return scene;
}

// The scene as a field file that readScene reads back.
void saveScene(const Scene& scene, const fs::path& path) {
    std::ofstream out(path);
    if (!out) throw cg::InputError(path.string() + ": cannot be written");
    out.precision(9);
    out << "# edited in the 24-implicits window\n";
    out << "bounds " << scene.lo.x << ' ' << scene.lo.y << ' ' << scene.lo.z << ' ' << scene.hi.x
        << ' ' << scene.hi.y << ' ' << scene.hi.z << '\n';
    out << "threshold " << scene.threshold << '\n';
    for (const Blob& b : scene.blobs)
        out << "blob " << b.centre.x << ' ' << b.centre.y << ' ' << b.centre.z << ' ' << b.radius
            << ' ' << b.weight << '\n';
    for (const Primitive& p : scene.primitives) {
        const Vec3& c = p.centre;
        switch (p.kind) {
        case Primitive::Kind::Sphere:
            out << "sphere " << c.x << ' ' << c.y << ' ' << c.z << ' ' << p.size.x << '\n';
            break;
        case Primitive::Kind::Torus:
            out << "torus " << c.x << ' ' << c.y << ' ' << c.z << ' ' << p.size.x << ' ' << p.size.y
                << '\n';
            break;
        case Primitive::Kind::Ellipsoid:
            out << "ellipsoid " << c.x << ' ' << c.y << ' ' << c.z << ' ' << p.size.x << ' '
                << p.size.y << ' ' << p.size.z << '\n';
            break;
        }
    }
    out << "smooth " << scene.smooth << '\n';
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
                       cg::kOut | cg::kScene | cg::kWidth | cg::kHeight | cg::kWindow | cg::kStudy |
                           cg::kQuiet);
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
            if (flags.window) { // first: with no display, it stops before anything is written
                // The window's last picture and scene, to look at again or to rerun with.
                const cg::TestBedOptions paper = windowPaper(scene, resolution);
                const Scene edited = sliceWindow(scene, resolution);
                const cg::Canvas slice = cg::testBedPicture(
                    paper, {}, [&](cg::Canvas& c, const std::vector<glm::dvec2>&) {
                        drawWindow(c, edited, resolution);
                    });
                slice.savePng((out / "slice.png").string(), kWindowPixelsPerMm);
                wrote("slice.png");
                saveScene(edited, out / "edited.txt");
                std::printf("wrote %s (rerun with --scene %s)\n", (out / "edited.txt").c_str(),
                            (out / "edited.txt").c_str());
            }
            contour.savePng((out / "contour.png").string(), kContourPixelsPerMm);
            wrote("contour.png");
        } else if (flags.window) {
            tasks.skip("the slice's window", {"24.1", "24.3"});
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
