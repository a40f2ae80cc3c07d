// Settle once, discharge many (issue 5, item 3): the cost per avalanche of a sweep over k
// apertures when each packing is settled once and discharged through every aperture (what the
// batch engine does), against settling a new packing for every run. Both sides run the same
// avalanches (the seed of a run does not depend on D), so the only difference is the settling.
//   sweep/settle_once/k             one settle_packing, then k discharge_packing
//   sweep/settle_each/k             k run_avalanche (settle + discharge each): the baseline
//   sweep/settle_once_quiescence/k  settle once, and the approximate quiescence end of the clog
//                                   window on (an option, off by default): what it buys on top
// The counter window_asleep is the share of clog windows that ended early and exactly because
// every grain fell asleep.
// Medium silo: 600 squares in 20 x 60 d, the paper's 5 s clog window. The ratio per k is printed
// after the table. Times are the benchmark thread's CPU time (the machine may be shared).
#include <benchmark/benchmark.h>
#include <time.h>

#include <cstdio>
#include <map>
#include <mutex>
#include <vector>

#include "clogbox/batch.h"
#include "clogbox/simulation.h"

using namespace clogbox;

namespace {

enum class Variant { kSettleEach, kSettleOnce, kSettleOnceQuiescence };
std::map<std::pair<Variant, int>, double> g_per_avalanche;  // (variant, k) -> CPU s per avalanche
std::mutex g_mutex;

Config medium_silo() {
  Config c;
  c.shape = Shape::kSquare;
  c.grains = 600;
  c.width = 20;
  c.height = 60;
  return c;
}

// k apertures spread over the paper's range, 1.5 .. 7 d.
std::vector<double> apertures(int k) {
  std::vector<double> out;
  for (int i = 0; i < k; ++i) out.push_back(k == 1 ? 3.5 : 1.5 + 5.5 * i / (k - 1));
  return out;
}

// CPU time of this thread: on a machine shared with other jobs, wall time measures the neighbours.
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void sweep(benchmark::State& state, Variant variant) {
  const int k = static_cast<int>(state.range(0));
  Config base = medium_silo();
  base.quiescence_shortcut = variant == Variant::kSettleOnceQuiescence;
  const auto ds = apertures(k);
  int64_t packing = 0;
  double seconds = 0;
  int64_t avalanches = 0, asleep = 0;
  const auto count = [&](const RunResult& r) {
    asleep += r.window_ended_asleep;
    benchmark::DoNotOptimize(r.size);
  };
  for (auto _ : state) {
    const double t0 = thread_cpu_seconds();
    const uint64_t seed = derive_run_seed(base.seed, base.shape, packing++);
    if (variant == Variant::kSettleEach) {
      for (double d : ds) count(run_avalanche(run_config(base, base.shape, d), seed));
    } else {
      const Packing p = settle_packing(base, seed);
      for (double d : ds) count(discharge_packing(run_config(base, base.shape, d), p, seed));
    }
    seconds += thread_cpu_seconds() - t0;
    avalanches += k;
  }
  state.counters["cpu_s_per_avalanche"] = seconds / static_cast<double>(avalanches);
  state.counters["window_asleep"] = static_cast<double>(asleep) / static_cast<double>(avalanches);
  std::lock_guard<std::mutex> lock(g_mutex);
  g_per_avalanche[{variant, k}] = seconds / static_cast<double>(avalanches);
}

void BM_SettleOnce(benchmark::State& state) { sweep(state, Variant::kSettleOnce); }
void BM_SettleEach(benchmark::State& state) { sweep(state, Variant::kSettleEach); }
void BM_SettleOnceQuiescence(benchmark::State& state) {
  sweep(state, Variant::kSettleOnceQuiescence);
}

// Each iteration is whole avalanches (seconds each): a few iterations are enough.
BENCHMARK(BM_SettleOnce)
    ->Name("sweep/settle_once")
    ->Arg(1)
    ->Arg(4)
    ->Arg(12)
    ->Iterations(2)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();
BENCHMARK(BM_SettleEach)
    ->Name("sweep/settle_each")
    ->Arg(1)
    ->Arg(4)
    ->Arg(12)
    ->Iterations(2)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();
BENCHMARK(BM_SettleOnceQuiescence)
    ->Name("sweep/settle_once_quiescence")
    ->Arg(1)
    ->Arg(4)
    ->Arg(12)
    ->Iterations(2)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::printf(
      "\nCPU per avalanche against settling anew for every run (600 squares, 20 x 60 d):\n");
  for (const auto& [key, seconds] : g_per_avalanche) {
    if (key.first == Variant::kSettleEach) continue;
    const auto each = g_per_avalanche.find({Variant::kSettleEach, key.second});
    if (each == g_per_avalanche.end()) continue;
    std::printf("  k = %2d apertures, %-32s %.2f s vs %.2f s, ratio %.2f\n", key.second,
                key.first == Variant::kSettleOnce ? "settle once (exact):"
                                                  : "settle once + quiescence (approx.):",
                seconds, each->second, seconds / each->second);
  }
  return 0;
}
