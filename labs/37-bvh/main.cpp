// Lab 37-bvh driver (given): builds the four structures over a bumpy sphere, checks each
// against the list on random rays, draws the sphere and a heat map of the work per pixel
// through each, and prints what each costs. With --window the heat map is live (pick the
// structure, the bins, the leaf size); with --study it measures build quality against build
// time and trace time; --rays asks your structures about rays of your own.
//
// clang-format off
//   tools/labs run 37-bvh                              out/37-bvh/*.png and a table
//   tools/labs run 37-bvh -- --triangles 200000        a bigger sphere
//   tools/labs run 37-bvh -- --window                  the heat map, live
//   tools/labs run 37-bvh -- --rays labs/37-bvh/data/rays.txt
//   tools/labs run 37-bvh -- --study --triangles 300000   also study.csv, study.png
// clang-format on
//
// Rays files: one ray a line, "ox oy oz dx dy dz" or "ox oy oz dx dy dz tMin tMax", '#' starts
// a comment; the direction may not be 0, and 0 <= tMin < tMax.
#include "accel.h"
#include "pictures.h"
#include "query.h"
#include "scenes.h"

#include <cg/cli.h>
#include <cg/error.h>
#include <cg/explorer.h>
#include <cg/image.h>
#include <cg/plot.h>
#include <cg/task_survey.h>
#include <cg/timing.h>
#include <imgui.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace fs = std::filesystem;
using namespace accel;

namespace {

cg::TaskSurvey surveyBvhTasks() {
    const Triangles one = {{{0, 0, 1}, {1, 0, 1}, {0, 1, 1}}};
    Ray ray;
    ray.origin = {0.2f, 0.2f, 0.0f};
    // clang-format off
    return cg::TaskSurvey("37-bvh", {
        {"37.1", "the watertight ray-triangle test", [&] {
             Hit h;
             intersectTriangle(prepareRay(ray), one[0], kInfinity, h); }},
        {"37.2", "the slab test", [&] {
             float t;
             boxEntry(PreparedRay{}, boxOf(one[0]), kInfinity, t); }},
        {"37.3", "the list", [&] { TraceStats s; traceList(one, ray, Query::Closest, s); }},
        {"37.4", "the grid's resolution", [&] { gridResolution(boxOf(one[0]), 1); }},
        {"37.4", "the grid's cells", [&] { buildGrid(one); }},
        {"37.5", "walking the grid", [&] { TraceStats s; traceGrid(Grid{}, ray, Query::Any, s); }},
        {"37.6", "the binned SAH build", [&] { buildBvh(one); }},
        {"37.7", "the BVH traversal", [&] { TraceStats s; traceBvh(Bvh{}, ray, Query::Any, s); }},
        {"37.8", "the kd-tree build", [&] { buildKdTree(one); }},
        {"37.8", "the kd-tree traversal", [&] {
             TraceStats s; traceKdTree(KdTree{}, ray, Query::Any, s); }},
    });
    // clang-format on
}

// The tasks each structure's queries go through.
std::vector<std::string> tasksFor(Structure s) {
    switch (s) {
    case Structure::List:
        return {"37.1", "37.3"};
    case Structure::Grid:
        return {"37.1", "37.2", "37.4", "37.5"};
    case Structure::Bvh:
        return {"37.1", "37.2", "37.6", "37.7"};
    case Structure::KdTree:
        return {"37.1", "37.2", "37.8"};
    }
    return {};
}

Structure structureNamed(const std::string& name) {
    for (Structure s : kStructures)
        if (structureName(s) == name) return s;
    return Structure::Bvh;
}

// ---------------------------------------------------------------- the rays file

std::vector<Ray> readRaysFile(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw cg::InputError(path + ": cannot open the rays file");
    std::vector<Ray> rays;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
        std::istringstream words(line);
        std::vector<std::string> w;
        for (std::string word; words >> word;)
            w.push_back(word);
        if (w.empty()) continue;
        if (w.size() != 6 && w.size() != 8)
            throw cg::InputError(path, number,
                                 "expected 6 numbers (ox oy oz dx dy dz) or 8 (and tMin tMax), "
                                 "found " +
                                     std::to_string(w.size()));
        double v[8] = {0, 0, 0, 0, 0, 0, 0, 1};
        for (std::size_t k = 0; k < w.size(); ++k)
            v[k] = cg::finiteNumber(w[k], path, number, "", "ox oy oz dx dy dz tMin tMax");
        Ray r;
        r.origin = glm::vec3(float(v[0]), float(v[1]), float(v[2]));
        r.direction = glm::vec3(float(v[3]), float(v[4]), float(v[5]));
        if (r.direction == glm::vec3(0.0f))
            throw cg::InputError(path, number, "the direction is 0: a ray needs a direction");
        if (w.size() == 8) {
            r.tMin = float(v[6]);
            r.tMax = float(v[7]);
            if (!(r.tMin >= 0 && r.tMin < r.tMax))
                throw cg::InputError(path, number,
                                     "tMin and tMax must satisfy 0 <= tMin < tMax, found " + w[6] +
                                         " and " + w[7]);
        }
        rays.push_back(r);
    }
    return rays;
}

void printRays(const std::vector<Ray>& rays, const Triangles& triangles,
               const BuildOptions& options, cg::TaskSurvey& tasks) {
    for (Structure s : kStructures)
        tasks.attempt("the rays file's answers (" + structureName(s) + ")", [&] {
            const auto q = makeQuery(s, triangles, options);
            std::printf("%s:\n", structureName(s).c_str());
            for (std::size_t k = 0; k < rays.size(); ++k) {
                TraceStats stats;
                const std::optional<Hit> h = q->closestHit(rays[k], stats);
                const bool any = q->anyHit(rays[k], stats);
                if (h)
                    std::printf("  ray %zu: triangle %d at t = %.9g (b1 %.6g, b2 %.6g); any hit: "
                                "%s\n",
                                k + 1, h->triangle, double(h->t), double(h->b1), double(h->b2),
                                any ? "yes" : "no");
                else
                    std::printf("  ray %zu: no hit; any hit: %s\n", k + 1, any ? "yes" : "no");
            }
        });
}

// ---------------------------------------------------------------- the summary

double secondsOf(const std::function<void()>& work) {
    const auto t0 = std::chrono::steady_clock::now();
    work();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Builds each structure, and prints its size, its build time, its agreement with the list on
// random rays, and its work and speed on the camera's rays.
void printSummary(const Triangles& triangles, const BuildOptions& options,
                  const std::vector<Ray>& primary, cg::TaskSurvey& tasks, bool quiet) {
    Box bounds;
    for (const Triangle& t : triangles)
        bounds.grow(boxOf(t));
    Box around = bounds;
    around.lo -= 0.5f * bounds.extent();
    around.hi += 0.5f * bounds.extent();
    const std::vector<Ray> random = randomRays(200, around, bounds, 5);
    std::vector<std::optional<Hit>> truth;
    const bool haveTruth = tasks.attempt("the list's answers to 200 random rays", [&] {
        const auto list = makeQuery(Structure::List, triangles);
        for (const Ray& r : random) {
            TraceStats s;
            truth.push_back(list->closestHit(r, s));
        }
    });
    if (!quiet)
        std::printf("%zu triangles; %zu camera rays (the list: 256 of them)\n%-8s %10s %10s %10s "
                    "%8s %12s %12s %10s\n",
                    triangles.size(), primary.size(), "", "build ms", "nodes", "references",
                    "agrees", "nodes/ray", "tris/ray", "Mrays/s");
    for (Structure s : kStructures) {
        tasks.attempt("the " + structureName(s) + "'s summary", [&] {
            std::unique_ptr<RayQuery> q;
            const double build = secondsOf([&] { q = makeQuery(s, triangles, options); });
            int agree = 0;
            for (std::size_t k = 0; k < random.size() && haveTruth; ++k) {
                TraceStats st;
                const std::optional<Hit> h = q->closestHit(random[k], st);
                agree += h.has_value() == truth[k].has_value() &&
                         (!h || std::abs(h->t - truth[k]->t) <= 1e-6f * truth[k]->t);
            }
            // The list answers a few hundred of the camera's rays (each tests every triangle).
            const std::size_t count =
                s == Structure::List ? std::min<std::size_t>(primary.size(), 256) : primary.size();
            TraceStats st;
            const double trace = secondsOf([&] {
                for (std::size_t k = 0; k < count; ++k)
                    q->closestHit(primary[(k * 7919) % primary.size()], st);
            });
            const double n = double(std::max<std::size_t>(count, 1));
            if (!quiet)
                std::printf("%-8s %10.2f %10zu %10zu %4d/%-3zu %12.1f %12.1f %10.3g\n",
                            structureName(s).c_str(), build * 1e3, q->nodes(), q->references(),
                            agree, haveTruth ? random.size() : 0, st.nodesVisited / n,
                            st.trianglesTested / n, n / trace * 1e-6);
        });
    }
}

// ---------------------------------------------------------------- the study

// SAH cost of a built BVH, relative to its root's area (§37.6.3).
double sahCost(const Bvh& bvh) {
    if (bvh.nodes.empty()) return 0;
    const double root = Box{bvh.nodes[0].lo, bvh.nodes[0].hi}.area();
    double cost = 0;
    for (const BvhNode& n : bvh.nodes) {
        const double a = root > 0 ? Box{n.lo, n.hi}.area() / root : 1.0;
        cost += a * (n.count > 0 ? kIntersectionCost * n.count : kTraversalCost);
    }
    return cost;
}

void runStudy(const Triangles& triangles, const std::vector<Ray>& primary, const fs::path& out,
              bool quiet) {
    std::vector<std::optional<Hit>> hits;
    {
        const Bvh reference = buildBvh(triangles);
        for (const Ray& r : primary) {
            TraceStats s;
            hits.push_back(traceBvh(reference, r, Query::Closest, s));
        }
    }
    const std::vector<Ray> diffuse = diffuseRays(triangles, primary, hits, 7);
    cg::CsvTable csv({"structure", "bins", "max_leaf", "build_ms", "sah_cost", "nodes_per_ray",
                      "triangles_per_ray", "diffuse_nodes_per_ray", "diffuse_triangles_per_ray",
                      "primary_ns_per_ray", "diffuse_ns_per_ray"});
    struct Series {
        std::vector<double> build, work, nanoseconds;
    };
    std::map<std::string, Series> series;
    auto measure = [&](const std::string& name, int bins, int leaf, const auto& build,
                       const auto& trace, double sah) {
        const double buildS = cg::medianSeconds(3, build);
        TraceStats st, sd;
        for (const Ray& r : primary)
            trace(r, st);
        for (const Ray& r : diffuse)
            trace(r, sd);
        const double n = double(primary.size()), nd = double(diffuse.size());
        const double primaryS = cg::medianSeconds(3, [&] {
            TraceStats s;
            for (const Ray& r : primary)
                trace(r, s);
        });
        const double diffuseS = cg::medianSeconds(3, [&] {
            TraceStats s;
            for (const Ray& r : diffuse)
                trace(r, s);
        });
        const double pns = primaryS / n * 1e9, dns = diffuseS / double(diffuse.size()) * 1e9;
        csv.addRow({name, std::to_string(bins), std::to_string(leaf),
                    cg::CsvTable::number(buildS * 1e3), cg::CsvTable::number(sah),
                    cg::CsvTable::number(st.nodesVisited / n),
                    cg::CsvTable::number(st.trianglesTested / n),
                    cg::CsvTable::number(sd.nodesVisited / nd),
                    cg::CsvTable::number(sd.trianglesTested / nd), cg::CsvTable::number(pns),
                    cg::CsvTable::number(dns)});
        if (!quiet)
            std::printf("%-8s bins %3d leaf %3d: build %8.1f ms, SAH %7.2f, %6.1f nodes and "
                        "%6.1f triangles a ray, %7.0f ns a primary ray, %7.0f ns a diffuse ray\n",
                        name.c_str(), bins, leaf, buildS * 1e3, sah, st.nodesVisited / n,
                        st.trianglesTested / n, pns, dns);
        return std::tuple{buildS * 1e3, double(sd.nodesVisited + sd.trianglesTested) / nd, dns};
    };
    auto record = [&](const std::string& label, const std::tuple<double, double, double>& m) {
        series[label].build.push_back(std::get<0>(m));
        series[label].work.push_back(std::get<1>(m));
        series[label].nanoseconds.push_back(std::get<2>(m));
    };
    for (int leaf : {1, 4, 16}) {
        const std::string label = "BVH, leaves of at most " + std::to_string(leaf);
        for (int bins : {2, 4, 8, 16, 32, 64}) {
            const BuildOptions o{bins, leaf};
            const Bvh bvh = buildBvh(triangles, o);
            record(label,
                   measure(
                       "bvh", bins, leaf, [&] { (void)buildBvh(triangles, o); },
                       [&](const Ray& r, TraceStats& s) { traceBvh(bvh, r, Query::Closest, s); },
                       sahCost(bvh)));
        }
    }
    for (int leaf : {1, 4, 16}) {
        const KdTree kd = buildKdTree(triangles, leaf);
        record("kd-tree, leaves of 1, 4, 16",
               measure(
                   "kd-tree", 0, leaf, [&] { (void)buildKdTree(triangles, leaf); },
                   [&](const Ray& r, TraceStats& s) { traceKdTree(kd, r, Query::Closest, s); }, 0));
    }
    for (float density : {0.5f, 2.0f, 8.0f}) {
        const Grid grid = buildGrid(triangles, density);
        record("grid, 0.5, 2, 8 cells a triangle",
               measure(
                   "grid", 0, 0, [&] { (void)buildGrid(triangles, density); },
                   [&](const Ray& r, TraceStats& s) { traceGrid(grid, r, Query::Closest, s); }, 0));
    }
    // The work per ray is counted, the same at every run; the time is the machine's.
    cg::LogLogPlot plot("Build time against work per ray, " + std::to_string(triangles.size()) +
                            " triangles",
                        "build time (ms, median of 3; BVH lines: 2 to 64 bins)",
                        "nodes + triangles per diffuse ray");
    cg::LogLogPlot time("Build time against trace time, " + std::to_string(triangles.size()) +
                            " triangles",
                        "build time (ms, median of 3; BVH lines: 2 to 64 bins)",
                        "time per diffuse ray (ns, median of 3)");
    for (const auto& [name, xy] : series) {
        plot.add(name, xy.build, xy.work);
        time.add(name, xy.build, xy.nanoseconds);
    }
    plot.setLegendCorner(cg::Corner::TopRight);
    time.setLegendCorner(cg::Corner::TopRight);
    cg::saveStudy(out, csv, {{"study.png", plot}, {"study_time.png", time}});
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Spatial data structures for ray queries: list, grid, BVH, kd-tree (book chapter "
                 "37)",
                 "37-bvh");
    cg::CommonFlags flags;
    flags.width = flags.height = 256;
    cg::addCommonFlags(app, flags,
                       cg::kOut | cg::kWidth | cg::kHeight | cg::kWindow | cg::kStudy | cg::kQuiet);
    int triangles = 20000;
    std::string structure = "bvh", raysFile;
    BuildOptions options;
    std::vector<std::string> names;
    for (Structure s : kStructures)
        names.push_back(structureName(s));
    app.add_option("--triangles", triangles, "Triangles of the bumpy sphere")
        ->check(CLI::Range(8, 4000000));
    app.add_option("--structure", structure, "The structure the window shows first")
        ->check(CLI::IsMember(names));
    app.add_option("--bins", options.bins, "BVH: SAH bins per axis")->check(CLI::Range(2, 256));
    app.add_option("--leaf-size", options.maxLeafSize, "BVH and kd-tree: largest leaf")
        ->check(CLI::Range(1, 64));
    app.add_option("--rays", raysFile, "Rays file: \"ox oy oz dx dy dz [tMin tMax]\" a line");

    return cg::runMain(app, argc, argv, [&] {
        const std::vector<Ray> rays =
            raysFile.empty() ? std::vector<Ray>{} : readRaysFile(raysFile);
        cg::TaskSurvey tasks = surveyBvhTasks();
        const Triangles mesh = bumpySphere(triangles);
        const cg::Camera camera = sphereCamera();
        const fs::path out(flags.out);
        fs::create_directories(out);
        auto write = [&](const cg::Image& image, const std::string& name) {
            cg::saveImage(image, (out / name).string());
            if (!flags.quiet) std::printf("wrote %s\n", (out / name).c_str());
        };

        // The pictures: the surface through the BVH; a heat map through each structure but
        // the list (every pixel would be the whole mesh).
        cg::Image picture;
        if (tasks.attempt("sphere.png", [&] {
                picture = shadedPicture(*makeQuery(Structure::Bvh, mesh, options), mesh, camera,
                                        flags.width, flags.height);
            }))
            write(picture, "sphere.png");
        for (Structure s : {Structure::Bvh, Structure::Grid, Structure::KdTree}) {
            const std::string name =
                s == Structure::Bvh ? "heatmap.png" : "heatmap_" + structureName(s) + ".png";
            if (tasks.attempt(name, [&] {
                    picture =
                        heatMap(*makeQuery(s, mesh, options), camera, flags.width, flags.height);
                }))
                write(picture, name);
        }

        const std::vector<Ray> primary = primaryRays(camera, flags.width, flags.height);
        printSummary(mesh, options, primary, tasks, flags.quiet);
        if (!rays.empty()) printRays(rays, mesh, options, tasks);

        if (flags.window) {
            Structure shown = structureNamed(structure);
            if (shown == Structure::List) shown = Structure::Bvh;
            if (!tasks.written(tasksFor(shown))) {
                tasks.skip("the heat map's window", tasksFor(shown));
            } else {
                int pick = int(shown);
                std::unique_ptr<RayQuery> q = makeQuery(shown, mesh, options);
                double mean = 0;
                cg::runExplorer(
                    "37-bvh: work per pixel (nodes or cells visited + triangles tested)",
                    [&] {
                        q = makeQuery(Structure(pick), mesh, options);
                        return heatMap(*q, camera, flags.width, flags.height, &mean);
                    },
                    [&] {
                        bool changed = false;
                        for (Structure s : {Structure::Grid, Structure::Bvh, Structure::KdTree})
                            if (tasks.written(tasksFor(s)))
                                changed |=
                                    ImGui::RadioButton(structureName(s).c_str(), &pick, int(s));
                        changed |= ImGui::SliderInt("bins", &options.bins, 2, 64);
                        changed |= ImGui::SliderInt("leaf size", &options.maxLeafSize, 1, 32);
                        ImGui::Text("%.1f work per pixel on average; white: %.0f or more", mean,
                                    kHeatMax);
                        return changed;
                    });
            }
        }
        if (flags.study)
            tasks.attempt("study.csv, study.png and study_time.png",
                          [&] { runStudy(mesh, primary, out, flags.quiet); });
        tasks.finish();
    });
}
