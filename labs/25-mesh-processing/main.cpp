// Lab 25-mesh-processing driver (given): reads a mesh, builds its half-edges with your Task 25.1
// (refusing a mesh that is not a manifold, with the reason), prints its topology, and draws its
// levels of detail by your quadric error metric, a noisy sphere smoothed with uniform and
// cotangent weights, a sheet bent through its Laplacian coordinates, and a triangle order before
// and after your reordering for the vertex cache; with --study, your QEM and meshoptimizer's
// meshopt_simplify at a row of triangle budgets, their time against their error.
//
// clang-format off
//   tools/labs run 25-mesh-processing                   out/25-mesh-processing/*.png: four pictures
//   tools/labs run 25-mesh-processing -- --mesh labs/25-mesh-processing/data/plate.obj
//   tools/labs run 25-mesh-processing -- --cache 32     the FIFO cache's size for cache.png
//   tools/labs run 25-mesh-processing -- --study        also study.csv, study.png, study_budget.png
//   tools/labs run 25-mesh-processing -- --window       a slider for the share of triangles kept
// clang-format on
#include "cg/cli.h"
#include "cg/error.h"
#include "cg/explorer.h"
#include "cg/mesh_io.h"
#include "cg/plot.h"
#include "cg/progress.h"
#include "cg/task_survey.h"
#include "cg/timing.h"
#include "distance.h"
#include "mesh_processing.h"
#include "pictures.h"
#include "shapes.h"

#include <imgui.h>
#include <meshoptimizer.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace mp;

namespace {

// Calls each task once on a trivial input, so a run lists every unwritten task; the driver then
// draws what the written tasks allow and names the rest.
cg::TaskSurvey surveyTasks() {
    static const TriMesh one = {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}, {}};
    // one's half-edges, written out: three along the triangle, three boundary ones around it.
    static const HalfEdgeMesh none{3, 1, {1, 2, 0, 0, 1, 2}, {3, 4, 5, 0, 1, 2}, {1, 2, 0, 5, 3, 4},
                                   {2, 0, 1, 4, 5, 3}, {0, 0, 0, -1, -1, -1}, {5, 3, 4}};
    // clang-format off
    return cg::TaskSurvey("25-mesh-processing", {
        {"25.1", "half-edges", [] { buildHalfEdges(one); }},
        {"25.2", "one-rings", [] { vertexRing(none, 0); }},
        {"25.2", "boundary loops", [] { boundaryLoops(none); }},
        {"25.2", "the topology", [] { topology(none); }},
        {"25.3", "the quadrics", [] { faceQuadric({}, {}, {}); vertexQuadrics({}); quadricError({}, {}); }},
        {"25.3", "an edge's cost", [] { collapseCost({}, {}, {}, {}); }},
        {"25.4", "the simplification", [] { simplifyQem(one, 1); }},
        {"25.5", "the Laplacian", [] { laplacianMatrix(none, one.positions, Weights::Uniform); }},
        {"25.5", "differential coordinates", [] { differentialCoordinates({}, {}); }},
        {"25.5", "smoothing", [] { smooth(none, one.positions, Weights::Uniform, 0.5, 0); }},
        {"25.6", "the reconstruction", [] { reconstruct(none, one.positions, Weights::Uniform, one.positions, {{0, {}}}, 1.0); }},
        {"25.7", "the ACMR", [] { acmr({}, 0, 16); }},
        {"25.8", "the reordering", [] { reorderForCache({}, 0, 16); }},
    });
    // clang-format on
}

// meshopt_simplify to at most `target` triangles (no error bound: the budget alone stops it);
// the result keeps the positions it used, the others dropped.
TriMesh meshoptSimplify(const TriMesh& mesh, int target) {
    std::vector<float> xyz;
    for (const glm::dvec3& p : mesh.positions)
        xyz.insert(xyz.end(), {float(p.x), float(p.y), float(p.z)});
    std::vector<unsigned> indices, out(3 * mesh.triangles.size());
    for (const glm::ivec3& t : mesh.triangles)
        indices.insert(indices.end(), {unsigned(t.x), unsigned(t.y), unsigned(t.z)});
    const std::size_t n = meshopt_simplify(out.data(), indices.data(), indices.size(), xyz.data(),
                                           mesh.positions.size(), 3 * sizeof(float),
                                           3 * std::size_t(target), 1.0f, 0, nullptr);
    TriMesh m;
    std::map<unsigned, int> index;
    for (std::size_t i = 0; i < n; ++i)
        if (index.emplace(out[i], int(index.size())).second) m.positions.push_back(mesh.positions[out[i]]);
    for (std::size_t i = 0; i + 2 < n; i += 3)
        m.triangles.emplace_back(index[out[i]], index[out[i + 1]], index[out[i + 2]]);
    return m;
}

// The study: both simplifiers at each budget (a share of the triangles), the median time of 3
// runs, the Hausdorff and RMS distance to the original as a share of its box's diagonal.
void runStudy(const TriMesh& mesh, const fs::path& out, bool quiet) {
    const std::vector<double> shares = {0.5, 0.25, 0.1, 0.05, 0.02, 0.01};
    cg::CsvTable csv({"method", "budget", "triangles", "seconds", "hausdorff", "rms"});
    std::map<std::string, std::vector<double>> tris, secs, rms, haus;
    const double diagonal = boxDiagonal(mesh);
    const int n = int(mesh.triangles.size());
    cg::Progress progress("study", long(2 * shares.size()), quiet);
    if (!quiet) std::printf("\n%-14s %8s %10s %12s %12s %12s\n", "method", "budget", "triangles", "ms (median)", "Hausdorff", "RMS");
    for (double share : shares) {
        const int budget = std::max(4, int(share * n));
        for (const std::string method : {"yours (QEM)", "meshoptimizer"}) {
            TriMesh result;
            const double s = cg::medianSeconds(3, [&] {
                result = method == "meshoptimizer" ? meshoptSimplify(mesh, budget) : simplifyQem(mesh, budget).mesh;
            });
            const MeshDistance d = meshDistance(mesh, result);
            const double h = d.hausdorff / diagonal, r = d.rms / diagonal;
            csv.addRow({method, std::to_string(budget), std::to_string(result.triangles.size()),
                        cg::CsvTable::number(s), cg::CsvTable::number(h), cg::CsvTable::number(r)});
            tris[method].push_back(double(result.triangles.size()));
            secs[method].push_back(s);
            rms[method].push_back(r);
            haus[method].push_back(h);
            if (!quiet)
                std::printf("%-14s %8d %10zu %12.3g %12.3g %12.3g\n", method.c_str(), budget,
                            result.triangles.size(), s * 1e3, h, r);
            progress.advance();
        }
    }
    cg::LogLogPlot plot("Simplification: time against error (one point per triangle budget)",
                        "RMS distance to the original (share of the box diagonal)",
                        "seconds (median of 3 runs)");
    cg::LogLogPlot budgetPlot("Simplification: error against the triangles kept", "triangles",
                              "distance to the original (share of the box diagonal)");
    for (const std::string method : {"yours (QEM)", "meshoptimizer"}) {
        plot.add(method, rms[method], secs[method]);
        budgetPlot.add(method + ", RMS", tris[method], rms[method]);
        budgetPlot.add(method + ", Hausdorff", tris[method], haus[method], true);
    }
    plot.setLegendCorner(cg::Corner::TopRight);
    budgetPlot.setLegendCorner(cg::Corner::BottomLeft);
    cg::saveStudy(out, csv, {{"study.png", plot}, {"study_budget.png", budgetPlot}});
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Meshes: half-edges, topology, QEM level of detail, Laplacian smoothing and "
                 "coordinates, vertex-cache order (book chapter 25)",
                 "25-mesh-processing");
    cg::CommonFlags flags;
    flags.width = kPictureSize;
    cg::addCommonFlags(app, flags, cg::kOut | cg::kWidth | cg::kWindow | cg::kStudy | cg::kQuiet);
    std::string meshFile = std::string(CG_LAB_DATA_DIR) + "/bumpy.obj";
    int cacheSize = 16;
    app.add_option("--mesh", meshFile, "The mesh to build, measure and simplify (.obj or .ply)");
    app.add_option("--cache", cacheSize, "The FIFO vertex cache's size for cache.png")
        ->check(CLI::Range(3, 64));

    return cg::runMain(app, argc, argv, [&] {
        cg::TaskSurvey tasks = surveyTasks();
        const TriMesh mesh = cg::loadMesh(meshFile); // read and checked before anything is drawn
        if (mesh.triangles.empty()) throw cg::InputError(meshFile + ": no faces");
        const int size = flags.width;
        const fs::path out(flags.out);
        std::vector<std::pair<std::string, cg::Image>> pictures;

        const bool manifold = tasks.attempt("the half-edges of " + meshFile, [&] {
            HalfEdgeMesh h;
            try {
                h = buildHalfEdges(mesh);
            } catch (const NotManifold& e) {
                throw cg::InputError(meshFile + ": not a manifold: " + e.what());
            }
            tasks.attempt("the topology of " + meshFile, [&] {
                const Topology t = topology(h);
                if (!flags.quiet)
                    std::printf("%s: V = %d, E = %d, F = %d, chi = %d, %d boundary loops, %d "
                                "components, genus %d\n",
                                fs::path(meshFile).filename().c_str(), t.vertices, t.edges, t.faces,
                                t.euler, t.boundaries, t.components, t.genus);
            });
        });
        if (manifold) {
            tasks.attempt("lod.png", [&] {
                cg::Progress progress("simplifying", 1, flags.quiet);
                pictures.emplace_back("lod.png", lodPicture(mesh, size));
                progress.advance();
            });
        } else {
            tasks.skip("lod.png", {"25.1"});
        }
        tasks.attempt("smooth.png", [&] { pictures.emplace_back("smooth.png", smoothPicture(size)); });
        tasks.attempt("deform.png", [&] { pictures.emplace_back("deform.png", deformPicture(size)); });
        tasks.attempt("cache.png", [&] {
            pictures.emplace_back("cache.png", cachePicture(cacheSize, size));
            const TriMesh m = bumpySphere(3);
            const int v = int(m.positions.size());
            const std::vector<glm::ivec3> order = reorderForCache(m.triangles, v, cacheSize);
            if (!flags.quiet)
                std::printf("cache of %d: ACMR %.3f before reordering, %.3f after\n", cacheSize,
                            acmr(m.triangles, v, cacheSize), acmr(order, v, cacheSize));
        });

        // The window: the mesh at the share of its triangles a slider keeps.
        if (flags.window && manifold && tasks.written({"25.4"})) {
            float keep = 10.0f; // percent
            const cg::Camera camera = meshCamera(mesh);
            cg::Image live;
            cg::runExplorer(
                "25-mesh-processing: level of detail by your QEM",
                [&] {
                    const int target = std::max(1, int(keep / 100.0f * float(mesh.triangles.size())));
                    live = meshPicture(simplifyQem(mesh, target).mesh, camera, size);
                    return live;
                },
                [&] {
                    ImGui::SetNextItemWidth(180);
                    return ImGui::SliderFloat("kept", &keep, 0.5f, 100.0f, "%.1f %%",
                                              ImGuiSliderFlags_Logarithmic);
                });
            pictures.emplace_back("lod_live.png", live);
        } else if (flags.window) {
            tasks.skip("the window", {"25.1", "25.4"});
        }

        fs::create_directories(out);
        for (const auto& [name, image] : pictures) {
            cg::saveImage(image, (out / name).string());
            if (!flags.quiet) std::printf("wrote %s\n", (out / name).c_str());
        }
        if (flags.study) {
            if (manifold)
                tasks.attempt("study.csv, study.png and study_budget.png",
                              [&] { runStudy(mesh, out, flags.quiet); });
            else
                tasks.skip("the study", {"25.1"});
        }
        tasks.finish(); // exit code 2 naming what is left, once the pictures are written
    });
}
