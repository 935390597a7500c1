// Memory bandwidth of this machine, the yardstick for the force passes'
// traffic (docs/design.md section 8.1): a STREAM-style triad a = b + s c
// over three arrays of doubles, 1 and 2 threads, at two working sets: 12 MiB
// (the default brain's hot set per force evaluation, which may stay in the
// last-level cache) and 384 MiB (main memory). The counter GB_per_s counts
// 24 bytes per element (two reads, one write; the write-allocate read of a
// is not counted, as in STREAM). Every label names the CPU.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <string>
#include <vector>

#include "cpu_label.hpp"

namespace {

void BM_Triad(benchmark::State& st) {
  const std::size_t mib = static_cast<std::size_t>(st.range(0));
  const int threads = static_cast<int>(st.range(1));
  const std::size_t n = mib * (1u << 20) / (3 * sizeof(double));
  std::vector<double> a(n), b(n, 1.0), c(n, 2.0);
  const double s = 0.5;
  const long nn = static_cast<long>(n);
  for (auto _ : st) {
#pragma omp parallel for schedule(static) num_threads(threads)
    for (long i = 0; i < nn; ++i) a[i] = b[i] + s * c[i];
    benchmark::DoNotOptimize(a.data());
    benchmark::ClobberMemory();
  }
  st.counters["GB_per_s"] = benchmark::Counter(24.0 * static_cast<double>(n) / 1e9,
                                               benchmark::Counter::kIsIterationInvariantRate);
  st.SetLabel(std::to_string(mib) + " MiB, " + std::to_string(threads) + " thread(s), " +
              cpu_model_name());
}

}  // namespace

BENCHMARK(BM_Triad)
    ->Args({12, 1})
    ->Args({12, 2})
    ->Args({384, 1})
    ->Args({384, 2})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
