// Lab 24 benchmark (not a test): marching cubes' cells per second on the torus of the study at
// 32 and 96 cells across (sampling left out: only the marching), and sphere tracing's rays per
// second on the default scene of blobs (64 x 64 rays, march and bisection).
//   tools/labs build lab24_solution_benchmark && build/bin/24-implicits-solution-benchmark
#include "implicits.h"
#include "pictures.h"
#include "scene.h"

#include <benchmark/benchmark.h>

using namespace implicits;

namespace {

void BM_MarchingCubes(benchmark::State& state) {
    const int n = int(state.range(0));
    const double side = 2 * 1.4 * 1.1, h = side / n;
    const Grid3 grid = sampleGrid([](Vec3 p) { return torusField(p, Vec3(0.0), 1, 0.4); },
                                  Vec3(-side / 2, -side / 2, -0.5), h, n, n, int(1.0 / h) + 1);
    std::size_t triangles = 0;
    for (auto _ : state) {
        const cg::TriMesh m = marchingCubes(grid);
        triangles = m.triangles.size();
        benchmark::DoNotOptimize(m.triangles.data());
    }
    const double cells = double(grid.nx) * grid.ny * grid.nz;
    state.counters["cells/s"] =
        benchmark::Counter(cells * double(state.iterations()), benchmark::Counter::kIsRate);
    state.counters["triangles"] = double(triangles);
}
BENCHMARK(BM_MarchingCubes)->Arg(32)->Arg(96)->Unit(benchmark::kMillisecond);

void BM_SphereTrace(benchmark::State& state) {
    const Scene scene = readScene(std::string(CG_LAB_DATA_DIR) + "/blobs.txt");
    for (auto _ : state) {
        const Traced t = tracedPicture(scene, 64, 64);
        benchmark::DoNotOptimize(t.image.data.data());
    }
    state.counters["rays/s"] =
        benchmark::Counter(64.0 * 64 * double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SphereTrace)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
