// Lab 38 benchmark (not a test): the binned rasterizer's fill rate on triangles of about 10,
// 1000 and 100,000 pixels on a 1024x1024 screen (about 2^20 pixels of triangles in all, as lab
// 15's benchmark draws them), on 1 and 2 threads, and set-up plus binning alone.
//   tools/labs build lab38_solution_benchmark && build/bin/38-gpu-architecture-solution-benchmark
// Compare with lab 15's in the same run (handouts/38-gpu-architecture.md, "The benchmark").
#include "render.h"
#include "study.h"

#include <benchmark/benchmark.h>
#include <cg/parallel.h>

using namespace gpu;

namespace {

constexpr int kSize = 1024; // screen, pixels

// Set-up, binning and every tile, as rasterizeBinned does them, into buffers cleared outside
// the timing (lab 15's benchmark clears its buffers outside the timing too).
void BM_Binned(benchmark::State& state) {
    const double area = double(state.range(0));
    const int threads = int(state.range(1)), tile = int(state.range(2));
    const Scene scene =
        randomScene(kSize, kSize, std::max(1, int(double(1 << 20) / area)), area, 15);
    const cg::ThreadLimit limit(threads);
    FrameBuffers fb(kSize, kSize);
    QuadStats stats;
    for (auto _ : state) {
        state.PauseTiming();
        fb.clear();
        state.ResumeTiming();
        const std::vector<TriangleSetup> setups = setupAll(scene.triangles);
        const Bins bins = binTriangles(setups, kSize, kSize, tile);
        std::vector<QuadStats> perTile(bins.tiles.size());
        cg::parallelFor(0, long(bins.tiles.size()), [&](long t) {
            rasterizeTile(bins, int(t), setups, fb, perTile[size_t(t)]);
        });
        benchmark::DoNotOptimize(fb.depth.data());
        stats = QuadStats{};
        for (const QuadStats& q : perTile)
            stats += q;
    }
    state.counters["Mpixels/s"] = benchmark::Counter(double(scene.triangles.size()) * area * 1e-6,
                                                     benchmark::Counter::kIsIterationInvariantRate);
    state.counters["helper_fraction"] = double(stats.helpers) / double(4 * stats.quads);
    state.SetLabel(std::to_string(threads) + " thread" + (threads == 1 ? "" : "s") + ", tile " +
                   std::to_string(tile));
}
// Per-thread CPU time is what lab 15's rate is per (its benchmark's default); the thread
// scaling is read from the real time, which only an idle machine makes meaningful.
BENCHMARK(BM_Binned)
    ->Args({10, 1, 32})
    ->Args({1000, 1, 32})
    ->Args({1000, 1, 64})
    ->Args({1000, 1, 128})
    ->Args({100000, 1, 32})
    ->Args({10, 2, 32})
    ->Args({1000, 2, 32})
    ->Args({100000, 2, 32})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Binned)
    ->Args({1000, 1, 32})
    ->Args({1000, 2, 32})
    ->Name("BM_BinnedRealTime")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Set-up and binning alone: the front end's share of the frame.
void BM_SetupAndBin(benchmark::State& state) {
    const double area = double(state.range(0));
    const Scene scene = randomScene(kSize, kSize, int(double(1 << 20) / area), area, 15);
    for (auto _ : state) {
        const Bins bins = binTriangles(setupAll(scene.triangles), kSize, kSize, 32);
        benchmark::DoNotOptimize(bins.tiles.data());
    }
}
BENCHMARK(BM_SetupAndBin)->Arg(10)->Arg(1000)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
