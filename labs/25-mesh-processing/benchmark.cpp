// Lab 25-mesh-processing benchmark (not a test): collapses per second of your simplifyQem
// against meshoptimizer's meshopt_simplify on the same bumpy sphere, each to a tenth of its
// triangles, on one thread. Every time is the median of several runs, both measured in the same
// run, so a busy machine slows both alike. A collapse removes one vertex: meshoptimizer's count
// is the vertices its result no longer uses.
//   tools/labs build lab25_solution_benchmark && build/bin/25-mesh-processing-solution-benchmark [LEVELS]
#include "mesh_processing.h"
#include "shapes.h"

#include <cg/timing.h>
#include <cstdio>
#include <cstdlib>
#include <meshoptimizer.h>
#include <set>
#include <vector>

using namespace mp;

int main(int argc, char** argv) {
    const int levels = argc > 1 ? std::atoi(argv[1]) : 5;
    constexpr int kRuns = 5;
    const TriMesh mesh = bumpySphere(levels);
    const int target = int(mesh.triangles.size()) / 10;
    std::printf("bumpySphere(%d): %zu vertices, %zu triangles, to %d triangles, median of %d runs\n",
                levels, mesh.positions.size(), mesh.triangles.size(), target, kRuns);

    int collapses = 0;
    Simplified mine;
    const double ours = cg::medianSeconds(kRuns, [&] { mine = simplifyQem(mesh, target); });
    collapses = mine.collapses;

    std::vector<float> xyz;
    for (const glm::dvec3& p : mesh.positions) xyz.insert(xyz.end(), {float(p.x), float(p.y), float(p.z)});
    std::vector<unsigned> indices, out(3 * mesh.triangles.size());
    for (const glm::ivec3& t : mesh.triangles)
        indices.insert(indices.end(), {unsigned(t.x), unsigned(t.y), unsigned(t.z)});
    std::size_t kept = 0;
    const double theirs = cg::medianSeconds(kRuns, [&] {
        kept = meshopt_simplify(out.data(), indices.data(), indices.size(), xyz.data(),
                                mesh.positions.size(), 3 * sizeof(float), 3 * std::size_t(target),
                                1.0f, 0, nullptr);
    });
    const std::set<unsigned> used(out.begin(), out.begin() + long(kept));
    const int theirCollapses = int(mesh.positions.size() - used.size());

    std::printf("%-14s %10s %12s %12s %16s\n", "method", "triangles", "collapses", "ms", "collapses/s");
    std::printf("%-14s %10zu %12d %12.2f %16.3g\n", "yours (QEM)", mine.mesh.triangles.size(),
                collapses, ours * 1e3, collapses / ours);
    std::printf("%-14s %10zu %12d %12.2f %16.3g\n", "meshoptimizer", kept / 3, theirCollapses,
                theirs * 1e3, theirCollapses / theirs);
    std::printf("meshoptimizer does %.1f times as many collapses per second\n",
                (theirCollapses / theirs) / (collapses / ours));
    return 0;
}
