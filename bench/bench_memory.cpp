// The allocator policy of clogbox/memory.h, measured: whole avalanches (600 squares, 20 x 60 d,
// the paper's 5 s clog window) with glibc's default trim and mmap thresholds against the engine's
// retaining policy, interleaved per seed on this thread. CPU time counts the kernel's share too
// (page faults), which is what the policy removes. The benchmark fails if the two policies give
// different avalanches (state_hash).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cstdio>

#include "clogbox/memory.h"
#include "clogbox/simulation.h"
#include "clogbox/thread_cpu_time.h"

using namespace clogbox;

namespace {

double g_default = 0, g_retaining = 0;  // CPU s per avalanche

long minor_faults() {
  rusage u{};
  getrusage(RUSAGE_THREAD, &u);
  return u.ru_minflt;
}

void BM_AllocatorPolicy(benchmark::State& state) {
  Config c;
  c.shape = Shape::kSquare;
  c.grains = 600;
  c.height = 60;
  int64_t run = 0;
  double seconds[2] = {0, 0};
  long faults[2] = {0, 0};
  for (auto _ : state) {
    const uint64_t seed = derive_run_seed(c.seed, c.shape, run++);
    uint64_t hash[2] = {0, 0};
    for (int retain = 0; retain < 2; ++retain) {
      use_retaining_allocator(retain != 0);
      const long f0 = minor_faults();
      const double t0 = thread_cpu_seconds();
      hash[retain] = run_avalanche(c, seed).state_hash;
      seconds[retain] += thread_cpu_seconds() - t0;
      faults[retain] += minor_faults() - f0;
    }
    if (hash[0] != hash[1]) {
      state.SkipWithError("the allocator policy changed an avalanche");
      return;
    }
  }
  use_retaining_allocator(true);
  const double n = static_cast<double>(run);
  g_default = seconds[0] / n;
  g_retaining = seconds[1] / n;
  state.counters["default_s"] = g_default;
  state.counters["retaining_s"] = g_retaining;
  state.counters["default_faults"] = static_cast<double>(faults[0]) / n;
  state.counters["retaining_faults"] = static_cast<double>(faults[1]) / n;
}

BENCHMARK(BM_AllocatorPolicy)
    ->Name("avalanche/allocator")
    ->Iterations(3)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (g_retaining > 0)
    std::printf("\nCPU s per avalanche: glibc default thresholds %.2f, retaining %.2f: x%.2f\n",
                g_default, g_retaining, g_default / g_retaining);
  return 0;
}
