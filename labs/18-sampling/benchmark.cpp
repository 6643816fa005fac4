// Lab 18 benchmark (not a test): your O(n^2) DFT against FFTW's O(n log n) FFT on the same
// random complex signal of n = 256, 4096 and 65536 samples, one thread. At 65536 your sum makes
// 4.3 billion complex multiply-adds: one iteration.
//   tools/labs build lab18_solution_benchmark && build/bin/18-sampling-solution-benchmark
#include "sampling.h"

#include <benchmark/benchmark.h>
#include <cg/rng.h>
#include <fftw3.h>

using namespace sampling;

namespace {

Spectrum randomSignal(int n) {
    cg::Rng rng(18);
    Spectrum x(static_cast<size_t>(n));
    for (Complex& v : x)
        v = Complex(rng.uniformDouble() - 0.5, rng.uniformDouble() - 0.5);
    return x;
}

void BM_StudentDft(benchmark::State& state) {
    const Spectrum x = randomSignal(int(state.range(0)));
    for (auto _ : state) {
        Spectrum X = dft(x);
        benchmark::DoNotOptimize(X.data());
    }
    state.counters["n"] = double(state.range(0));
}
BENCHMARK(BM_StudentDft)->Arg(256)->Arg(4096)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_StudentDft)->Arg(65536)->Iterations(1)->Unit(benchmark::kMicrosecond);

// FFTW's plan is made once (FFTW_MEASURE: it times a few algorithms first), outside the loop,
// as a program that transforms many signals of one size would.
void BM_Fftw(benchmark::State& state) {
    const int n = int(state.range(0));
    const Spectrum x = randomSignal(n);
    fftw_complex* in = fftw_alloc_complex(size_t(n));
    fftw_complex* out = fftw_alloc_complex(size_t(n));
    fftw_plan plan = fftw_plan_dft_1d(n, in, out, FFTW_FORWARD, FFTW_MEASURE);
    for (int j = 0; j < n; ++j)
        in[j][0] = x[size_t(j)].real(), in[j][1] = x[size_t(j)].imag();
    for (auto _ : state) {
        fftw_execute(plan);
        benchmark::DoNotOptimize(out);
    }
    fftw_destroy_plan(plan);
    fftw_free(in);
    fftw_free(out);
    state.counters["n"] = double(n);
}
BENCHMARK(BM_Fftw)->Arg(256)->Arg(4096)->Arg(65536)->Unit(benchmark::kMicrosecond);

} // namespace

BENCHMARK_MAIN();
