// Lab 19 benchmark (not a test): your separable resize against OpenImageIO's
// ImageBufAlgo::resize, one channel, one thread, the same kernel (mitchell, and lanczos3 for
// the shrink): 1024 x 1024 shrunk to 512 x 512 and 256 x 256, and enlarged to 2048 x 2048.
// Mpx/s counts output pixels a second.
//   tools/labs build lab19_solution_benchmark && build/bin/19-resample-solution-benchmark
#include "resample.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <benchmark/benchmark.h>
#include <cg/rng.h>

using namespace resample;

namespace {

constexpr int kIn = 1024;

cg::Grid randomGrid() {
    cg::Rng rng(19);
    cg::Grid g(kIn, kIn);
    for (double& v : g.values)
        v = rng.uniformDouble();
    return g;
}

cg::Filter filterOf(int64_t i) {
    return cg::kFilters[size_t(i)];
}

void BM_StudentResize(benchmark::State& state) {
    const cg::Grid in = randomGrid();
    const int out = int(state.range(0));
    const cg::Kernel kernel{filterOf(state.range(1))};
    for (auto _ : state) {
        cg::Grid g = resize(in, out, out, kernel, cg::Border::Clamp);
        benchmark::DoNotOptimize(g.values.data());
    }
    state.counters["Mpx/s"] = benchmark::Counter(
        double(out) * out * double(state.iterations()) / 1e6, benchmark::Counter::kIsRate);
    state.SetLabel(kernel.name());
}

// OpenImageIO's resize with the filter of the same name at its default width (the kernel's
// natural width times max(1, enlargement), in output pixels), float pixels, nthreads = 1.
void BM_OiioResize(benchmark::State& state) {
    const cg::Grid in = randomGrid();
    const int out = int(state.range(0));
    const cg::Kernel kernel{filterOf(state.range(1))};
    const char* oiioName = kernel.filter == cg::Filter::Mitchell ? "mitchell" : "lanczos3";
    OIIO::ImageBuf src(OIIO::ImageSpec(kIn, kIn, 1, OIIO::TypeDesc::FLOAT));
    std::vector<float> pixels(in.values.begin(), in.values.end());
    src.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, pixels.data());
    for (auto _ : state) {
        OIIO::ImageBuf dst(OIIO::ImageSpec(out, out, 1, OIIO::TypeDesc::FLOAT));
        OIIO::ImageBufAlgo::resize(dst, src, oiioName, 0.0f, OIIO::ROI(), 1);
        benchmark::DoNotOptimize(dst.localpixels());
    }
    state.counters["Mpx/s"] = benchmark::Counter(
        double(out) * out * double(state.iterations()) / 1e6, benchmark::Counter::kIsRate);
    state.SetLabel(oiioName);
}

// Arguments: the output's side, the kernel (3 = mitchell, 4 = lanczos3 in cg::kFilters).
BENCHMARK(BM_StudentResize)
    ->Args({512, 3})
    ->Args({256, 4})
    ->Args({2048, 3})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OiioResize)
    ->Args({512, 3})
    ->Args({256, 4})
    ->Args({2048, 3})
    ->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
