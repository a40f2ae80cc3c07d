// Settle once, discharge many (issue 5, item 3): the cost per avalanche of a sweep over k
// apertures when each packing is settled once and discharged through every aperture (what the
// batch engine does), against settling a new packing for every run.
//
// Each iteration takes a new packing seed and runs, on this thread:
//   each:  k x run_avalanche            (settle + discharge every run: the baseline)
//   once:  settle_packing, k x discharge_packing  (the sweep)
//   quiescence (second argument 1 only): once again, with the approximate quiescence end of the
//          clog window on (an option, off by default), to show what it adds.
// The legs are interleaved aperture by aperture (fresh avalanche, then the same one from the
// stored packing) so that a neighbour's load on a shared machine, or a busy sibling hyperthread,
// falls on both alike, and they run the same avalanches (a run's seed does not depend on D): the
// benchmark fails if any avalanche differs between them (state_hash). k = 1 does the same work
// twice and so shows the noise of the measurement (its ratio should be 1).
//
// Counters: ratio = once / each per avalanche; settle_share = settling's share of an avalanche
// in `each`, which bounds what reuse can save: perfect reuse gives 1 - settle_share * (k - 1) / k
// (k = 1 shows how far the measurement itself scatters around that).
// window_asleep = share of clog windows that ended early and exactly, every grain asleep.
// Medium silo: 600 squares in 20 x 60 d, the paper's 5 s clog window; with --paper-size the
// paper's silo instead (2000 squares in 20 x 180 d, k = 12 only, one packing: about 20
// CPU-minutes). Times are this thread's CPU time.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "clogbox/batch.h"
#include "clogbox/simulation.h"
#include "clogbox/thread_cpu_time.h"

using namespace clogbox;

namespace {

struct Summary {
  double each = 0, once = 0, quiescence = 0, settle_share = 0;  // CPU s per avalanche
};
std::map<int, Summary> g_summary;  // k -> measured
std::mutex g_mutex;

bool g_paper_size = false;  // --paper-size: the paper's silo instead of the medium one

Config bench_silo() {
  Config c;  // the paper's defaults: 2000 grains, 20 x 180 d, 5 s window
  c.shape = Shape::kSquare;
  if (!g_paper_size) {
    c.grains = 600;
    c.height = 60;
  }
  return c;
}

std::string silo_text() {
  const Config c = bench_silo();
  char buf[96];
  std::snprintf(buf, sizeof buf, "%d squares, %g x %g d, %g s window", c.grains, c.width, c.height,
                c.clog_timeout);
  return buf;
}

// k apertures spread over the paper's range, 1.5 .. 7 d.
std::vector<double> apertures(int k) {
  std::vector<double> out;
  for (int i = 0; i < k; ++i) out.push_back(k == 1 ? 3.5 : 1.5 + 5.5 * i / (k - 1));
  return out;
}

void BM_Sweep(benchmark::State& state) {
  const int k = static_cast<int>(state.range(0));
  const bool with_quiescence = state.range(1) != 0;
  const Config base = bench_silo();
  Config approx = base;
  approx.quiescence_shortcut = true;
  const auto ds = apertures(k);
  int64_t packing = 0, avalanches = 0, asleep = 0;
  double each = 0, once = 0, quiescence = 0, settle = 0;
  // Untimed warm-up: the process's first settle grows the allocator's arena (page faults) and
  // would be charged to the sweep's one settle, overstating settling's share.
  benchmark::DoNotOptimize(settle_packing(base, derive_run_seed(base.seed, base.shape, 0)));
  for (auto _ : state) {
    const uint64_t seed = derive_run_seed(base.seed, base.shape, packing++);
    // The sweep settles its packing once (and the quiescence leg its own, the same pile)...
    double t0 = thread_cpu_seconds();
    const Packing p = settle_packing(base, seed);
    const double settled = thread_cpu_seconds() - t0;
    settle += settled;
    once += settled;
    std::optional<Packing> q;
    if (with_quiescence) {
      t0 = thread_cpu_seconds();
      q = settle_packing(approx, seed);
      quiescence += thread_cpu_seconds() - t0;
    }
    // ...and then, aperture by aperture, the baseline settles anew and the sweep reuses: a change
    // of load on a shared machine (or a busy sibling hyperthread) falls on every leg alike.
    for (double d : ds) {
      const Config c = run_config(base, base.shape, d);
      t0 = thread_cpu_seconds();
      const RunResult fresh = run_avalanche(c, seed);
      const double t1 = thread_cpu_seconds();
      const RunResult reused = discharge_packing(c, p, seed);
      const double t2 = thread_cpu_seconds();
      each += t1 - t0;
      once += t2 - t1;
      asleep += reused.window_ended_asleep;
      if (reused.state_hash != fresh.state_hash) {
        state.SkipWithError("a reused packing gave a different avalanche from a fresh one");
        return;
      }
      if (q) {
        benchmark::DoNotOptimize(discharge_packing(run_config(approx, approx.shape, d), *q, seed));
        quiescence += thread_cpu_seconds() - t2;
      }
    }

    avalanches += k;
  }
  const double n = static_cast<double>(avalanches);
  // In `each` every avalanche settles its own packing: settling's share of one avalanche.
  Summary s{each / n, once / n, quiescence / n, settle * k / each};
  state.counters["each_s"] = s.each;
  state.counters["once_s"] = s.once;
  state.counters["ratio"] = s.once / s.each;
  state.counters["settle_share"] = s.settle_share;
  state.counters["window_asleep"] = static_cast<double>(asleep) / n;
  if (with_quiescence) state.counters["quiescence_ratio"] = s.quiescence / s.each;
  std::lock_guard<std::mutex> lock(g_mutex);
  g_summary[k] = s;  // quiescence stays 0 when that leg did not run
}

// Each iteration is whole avalanches (seconds each): a few iterations are enough.
void register_benchmarks() {
  auto* b = benchmark::RegisterBenchmark("sweep", BM_Sweep)
                ->ArgNames({"k", "quiescence"})
                ->Unit(benchmark::kSecond)
                ->UseRealTime();
  if (g_paper_size) {
    b->Args({12, 0})->Iterations(1);
  } else {
    b->Args({1, 0})->Args({4, 0})->Args({12, 1})->Iterations(2);
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Our one flag, taken out before Google Benchmark reads the rest.
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--paper-size")
      g_paper_size = true;
    else
      argv[kept++] = argv[i];
  }
  argc = kept;
  register_benchmarks();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (g_summary.empty()) return 0;  // --benchmark_list_tests, or a filter that ran nothing
  std::printf("\nCPU s per avalanche, settle once against settling anew for every run (%s):\n",
              silo_text().c_str());
  for (const auto& [k, s] : g_summary) {
    std::printf(
        "  k = %2d apertures: %.2f vs %.2f, ratio %.3f (settling is %.1f%% of an "
        "avalanche: perfect reuse would give %.3f)",
        k, s.once, s.each, s.once / s.each, 100 * s.settle_share, 1 - s.settle_share * (k - 1) / k);
    if (s.quiescence > 0)
      std::printf("; with the approximate quiescence end: ratio %.3f", s.quiescence / s.each);
    std::printf("\n");
  }
  return 0;
}
