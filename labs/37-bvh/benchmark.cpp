// Lab 37-bvh benchmark (not a test): your BVH (and grid and kd-tree) against Embree 3's
// rtcIntersect1 on one thread, on the same bumpy sphere and the same rays: coherent primary rays
// from the camera, and incoherent diffuse bounces from where those rays hit (found by Embree, so
// both race on exactly the same rays). Every time is the median of several runs; the ratio is
// taken within the run, so a busy machine slows both alike.
//   tools/labs build lab37_solution_benchmark && build/bin/37-bvh-solution-benchmark [TRIANGLES]
#include "accel.h"
#include "scenes.h"

#include <cg/timing.h>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <embree3/rtcore.h>
#include <functional>
#include <optional>
#include <string>
#include <vector>

using namespace accel;

namespace {

constexpr int kRuns = 5;   // median of 5 for each trace
constexpr int kSide = 512; // primary rays: 512 x 512

struct EmbreeScene {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    explicit EmbreeScene(const Triangles& t) {
        device = rtcNewDevice("threads=1");
        scene = rtcNewScene(device);
        RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
            g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * t.size()));
        auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
            g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), t.size()));
        for (std::size_t i = 0; i < t.size(); ++i) {
            const glm::vec3 p[3] = {t[i].p0, t[i].p1, t[i].p2};
            for (std::size_t k = 0; k < 3; ++k) {
                for (std::size_t c = 0; c < 3; ++c)
                    v[9 * i + 3 * k + c] = p[k][int(c)];
                idx[3 * i + k] = unsigned(3 * i + k);
            }
        }
        rtcCommitGeometry(g);
        rtcAttachGeometry(scene, g);
        rtcReleaseGeometry(g);
        rtcCommitScene(scene);
    }
    ~EmbreeScene() {
        rtcReleaseScene(scene);
        rtcReleaseDevice(device);
    }
    std::optional<Hit> closest(const Ray& r) const {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        RTCRayHit rh;
        rh.ray.org_x = r.origin.x;
        rh.ray.org_y = r.origin.y;
        rh.ray.org_z = r.origin.z;
        rh.ray.dir_x = r.direction.x;
        rh.ray.dir_y = r.direction.y;
        rh.ray.dir_z = r.direction.z;
        rh.ray.tnear = r.tMin;
        rh.ray.tfar = r.tMax;
        rh.ray.time = 0;
        rh.ray.mask = 0xffffffffu;
        rh.ray.id = 0;
        rh.ray.flags = 0;
        rh.hit.geomID = rh.hit.primID = rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(scene, &context, &rh);
        if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
        return Hit{rh.ray.tfar, int(rh.hit.primID), rh.hit.u, rh.hit.v};
    }
};

double seconds(const std::function<void()>& f) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Row {
    std::string name;
    double buildMs = 0, primary = 0, diffuse = 0; // rays per second
    double nodes = 0, tris = 0;                   // per primary ray
    double diffuseNodes = 0, diffuseTris = 0;     // per diffuse ray
};

template <typename Trace>
Row race(const std::string& name, double buildMs, const std::vector<Ray>& primary,
         const std::vector<Ray>& diffuse, const Trace& trace) {
    Row row{name, buildMs};
    TraceStats s;
    for (const Ray& r : primary)
        trace(r, s);
    row.nodes = double(s.nodesVisited) / double(primary.size());
    row.tris = double(s.trianglesTested) / double(primary.size());
    TraceStats d;
    for (const Ray& r : diffuse)
        trace(r, d);
    row.diffuseNodes = double(d.nodesVisited) / double(diffuse.size());
    row.diffuseTris = double(d.trianglesTested) / double(diffuse.size());
    volatile long sink = 0;
    auto all = [&](const std::vector<Ray>& rays) {
        return [&] {
            TraceStats st;
            long hits = 0;
            for (const Ray& r : rays)
                hits += trace(r, st).has_value();
            sink = sink + hits;
        };
    };
    row.primary = double(primary.size()) / cg::medianSeconds(kRuns, all(primary));
    row.diffuse = double(diffuse.size()) / cg::medianSeconds(kRuns, all(diffuse));
    return row;
}

} // namespace

int main(int argc, char** argv) {
    const int n = argc > 1 ? std::atoi(argv[1]) : 500000;
    if (n < 8) {
        std::fprintf(stderr, "usage: %s [TRIANGLES >= 8]\n", argv[0]);
        return 1;
    }
    const Triangles mesh = bumpySphere(n);
    std::printf("bumpy sphere: %zu triangles; %d x %d primary rays; one thread; medians of %d\n",
                mesh.size(), kSide, kSide, kRuns);

    std::optional<EmbreeScene> embree;
    const double embreeBuild = cg::medianSeconds(3, [&] {
        embree.reset();
        embree.emplace(mesh);
    });
    const std::vector<Ray> primary = primaryRays(sphereCamera(), kSide, kSide);
    std::vector<std::optional<Hit>> hits;
    for (const Ray& r : primary)
        hits.push_back(embree->closest(r));
    const std::vector<Ray> diffuse = diffuseRays(mesh, primary, hits, 3);
    std::printf("%zu diffuse rays from the primary hits\n\n", diffuse.size());

    std::vector<Row> rows;
    rows.push_back(race("Embree", embreeBuild * 1e3, primary, diffuse,
                        [&](const Ray& r, TraceStats&) { return embree->closest(r); }));
    Bvh bvh;
    const double bvhBuild = cg::medianSeconds(3, [&] { bvh = buildBvh(mesh); });
    rows.push_back(race("bvh", bvhBuild * 1e3, primary, diffuse, [&](const Ray& r, TraceStats& s) {
        return traceBvh(bvh, r, Query::Closest, s);
    }));
    // The mismatches with Embree's answers on the primary rays (its ray-triangle test is not
    // yours; a few rays grazing an edge may differ).
    long differ = 0;
    for (std::size_t k = 0; k < primary.size(); ++k) {
        TraceStats s;
        const std::optional<Hit> h = traceBvh(bvh, primary[k], Query::Closest, s);
        differ += h.has_value() != hits[k].has_value() ||
                  (h && std::abs(h->t - hits[k]->t) > 1e-5f * hits[k]->t);
    }
    KdTree kd;
    const double kdBuild = seconds([&] { kd = buildKdTree(mesh); });
    rows.push_back(
        race("kd-tree", kdBuild * 1e3, primary, diffuse,
             [&](const Ray& r, TraceStats& s) { return traceKdTree(kd, r, Query::Closest, s); }));
    Grid grid;
    const double gridBuild = seconds([&] { grid = buildGrid(mesh); });
    rows.push_back(
        race("grid", gridBuild * 1e3, primary, diffuse,
             [&](const Ray& r, TraceStats& s) { return traceGrid(grid, r, Query::Closest, s); }));

    std::printf("%-8s %9s | %9s %9s %11s %10s | %9s %9s %11s %10s\n", "", "build ms", "primary",
                "x Embree", "nodes/ray", "tris/ray", "diffuse", "x Embree", "nodes/ray",
                "tris/ray");
    for (const Row& r : rows)
        std::printf("%-8s %9.1f | %9.3f %9.2f %11.1f %10.1f | %9.3f %9.2f %11.1f %10.1f\n",
                    r.name.c_str(), r.buildMs, r.primary * 1e-6, r.primary / rows[0].primary,
                    r.nodes, r.tris, r.diffuse * 1e-6, r.diffuse / rows[0].diffuse, r.diffuseNodes,
                    r.diffuseTris);
    std::printf("\n(Mrays/s; Embree's node and triangle counts are its own and not counted.) "
                "The BVH's closest hits differ from Embree's on %ld of %zu "
                "primary rays.\n",
                differ, primary.size());
    return 0;
}
