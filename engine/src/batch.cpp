// The batch engine: a pool of threads, each with its own Box2D world at a time, taking work units
// (one packing, every aperture) from a shared counter.
#include "clogbox/batch.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

#include "clogbox/thread_cpu_time.h"

namespace clogbox {

namespace {
double sequence_wall(const std::vector<RunResult>& sequence) {
  double s = 0;
  for (const RunResult& r : sequence) s += r.wall_s;
  return s;
}

// A thread's CPU seconds to the microsecond: the digits below it are the order the clocks were read
// in, and the journal stays readable (0.282616, not 0.28261576400000005).
double to_microseconds(double seconds) { return std::round(seconds * 1e6) / 1e6; }

// Charges a sequence's CPU seconds to its avalanches in proportion to their real seconds (the
// simulation times each avalanche; the CPU clock is read around the whole sequence), so that
// they add up to the CPU seconds the sequence took. One avalanche (refill, tap) gets all of it.
void charge_cpu(std::vector<RunResult>& sequence, double cpu_s) {
  const double wall = sequence_wall(sequence);
  for (RunResult& r : sequence)
    r.cpu_s = to_microseconds(wall > 0 ? cpu_s * (r.wall_s / wall)
                                       : cpu_s / static_cast<double>(sequence.size()));
}
}  // namespace

std::vector<WorkUnit> plan_work(const Sweep& sweep, ShardSpec shard, const std::set<RunKey>& done) {
  // Canonical order, which alone decides the shard of a unit: shape-major.
  struct Indexed {
    int64_t run;
    size_t shape_index;
    WorkUnit unit;
  };
  std::vector<Indexed> mine;
  int64_t k = 0;
  for (size_t si = 0; si < sweep.shapes.size(); ++si) {
    for (int64_t run = 0; run < sweep.runs; ++run, ++k) {
      if (k % shard.count != shard.index) continue;
      WorkUnit u{sweep.shapes[si], run, {}};
      for (double d : sweep.apertures)
        if (!done.count(RunKey{u.shape, d, run})) u.apertures.push_back(d);
      if (!u.apertures.empty()) mine.push_back({run, si, std::move(u)});
    }
  }
  // Execution order: run-major, so a batch stopped early has every shape at every D.
  std::stable_sort(mine.begin(), mine.end(), [](const Indexed& a, const Indexed& b) {
    return a.run != b.run ? a.run < b.run : a.shape_index < b.shape_index;
  });
  std::vector<WorkUnit> out;
  out.reserve(mine.size());
  for (auto& m : mine) out.push_back(std::move(m.unit));
  return out;
}

int64_t count_runs(const std::vector<WorkUnit>& units) {
  int64_t n = 0;
  for (const auto& u : units) n += static_cast<int64_t>(u.apertures.size());
  return n;
}

Config run_config(const Config& base, Shape shape, double aperture) {
  Config c = base;
  c.shape = shape;
  c.aperture = aperture;
  return c;
}

int resolved_threads(int threads) {
  return threads > 0 ? threads
                     : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

int64_t run_batch(const Config& base, const std::vector<WorkUnit>& units, int threads,
                  const BatchCallbacks& callbacks) {
  threads = resolved_threads(threads);
  threads = static_cast<int>(std::min<size_t>(static_cast<size_t>(threads), units.size()));
  std::atomic<size_t> next{0};
  std::atomic<int64_t> completed{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;

  auto stop = [&] {
    return failed.load() || (callbacks.stop_requested && callbacks.stop_requested());
  };
  auto worker = [&] {
    try {
      while (!stop()) {
        const size_t i = next.fetch_add(1);
        if (i >= units.size()) break;
        const WorkUnit& unit = units[i];
        const uint64_t seed = derive_run_seed(base.seed, unit.shape, unit.run);
        // The packing does not depend on D (the aperture is closed while settling), so it is
        // settled once at the first aperture and every discharge starts from it.
        auto t0 = std::chrono::steady_clock::now();
        double cpu0 = thread_cpu_seconds();
        const Packing packing =
            settle_packing(run_config(base, unit.shape, unit.apertures.front()), seed);
        const double settle_wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double settle_cpu = thread_cpu_seconds() - cpu0;
        for (size_t a = 0; a < unit.apertures.size(); ++a) {
          if (a > 0 && stop()) break;
          const Config config = run_config(base, unit.shape, unit.apertures[a]);
          t0 = std::chrono::steady_clock::now();
          cpu0 = thread_cpu_seconds();
          std::unique_ptr<DischargeObserver> observer;
          if (callbacks.observe)
            observer = callbacks.observe({unit.shape, unit.apertures[a], unit.run}, config);
          // One avalanche for refill and tap; the whole sequence of the fill for unclog.
          std::vector<RunResult> sequence =
              discharge_sequence(config, packing, seed, observer.get());
          // The settle time is charged to the first discharge of the packing.
          sequence.front().wall_s +=
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() -
              sequence_wall(sequence) + (a == 0 ? settle_wall : 0);
          charge_cpu(sequence, thread_cpu_seconds() - cpu0 + (a == 0 ? settle_cpu : 0));
          for (size_t k = 0; k < sequence.size(); ++k) {
            const FinishedRun finished{
                {unit.shape, unit.apertures[a], unit.run, int(k)}, config, packing, sequence[k]};
            if (callbacks.on_run) callbacks.on_run(finished);
          }
          completed.fetch_add(1);
        }
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      failed = true;
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  if (threads >= 1) worker();  // the calling thread works too
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return completed.load();
}

Frame replay_final_frame(const Config& config, const Packing& packing, uint64_t seed) {
  Simulation sim(config, seed);
  sim.load(packing);
  if (sim.phase() == Phase::kSettled) {
    sim.open_aperture();
    while (!phase_is_final(sim.phase())) sim.advance(1 << 20);
  }
  return sim.frame();
}

}  // namespace clogbox
