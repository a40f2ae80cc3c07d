// Batches: many avalanches over a sweep of shapes x apertures x run indices, one Box2D world per
// thread. Results are keyed by (shape, D, run) so nothing depends on scheduling, and run seeds come
// from derive_run_seed(base, shape, run), never from D: a work unit is one (shape, run) packing,
// settled once and discharged through every aperture of the sweep.
#pragma once

#include <compare>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "clogbox/config.h"
#include "clogbox/frame.h"
#include "clogbox/precision_rule.h"
#include "clogbox/simulation.h"

namespace clogbox {

struct Sweep {
  std::vector<Shape> shapes;      // in the order given; duplicates removed
  std::vector<double> apertures;  // in the order given; duplicates removed
  int64_t runs = 0;               // run indices 0 .. runs-1 for every (shape, D)
};

// Shard i of n, 0-based (Slurm's array ids 0..n-1): unit k of the canonical order goes to shard
// k mod n.
struct ShardSpec {
  int index = 0;
  int count = 1;
};

// Text forms used by the CLI and the batch manifest. Each throws std::invalid_argument with a
// one-line message naming the bad value and what is allowed.
// "disk,square", or "all" for every shape.
std::vector<Shape> parse_shape_list(std::string_view text);
// Comma-separated items, each a number or an inclusive range "start:stop:step"
// ("2.5:4.5:0.5" = 2.5 3 3.5 4 4.5). Range values are rounded to 12 significant digits so
// 0.1 steps print as 2.8, not 2.8000000000000003.
std::vector<double> parse_aperture_list(std::string_view text);
// "i/n" with 0 <= i < n.
ShardSpec parse_shard(std::string_view text);
std::string format_shard(ShardSpec shard);  // "i/n"

// The key of one run. Ordered by shape (disk, triangle, ... octagon), then D, then run.
struct RunKey {
  Shape shape = Shape::kDisk;
  double aperture = 0;
  int64_t run = 0;
  int avalanche = 0;  // unclog protocol: the avalanche of the run's fill (always 0 otherwise)
  auto operator<=>(const RunKey&) const = default;
};

// One (shape, D) point of a sweep.
using PointKey = std::pair<Shape, double>;

// One settled packing to discharge through `apertures` (those of the sweep still to run, in the
// sweep's order).
struct WorkUnit {
  Shape shape = Shape::kDisk;
  int64_t run = 0;
  std::vector<double> apertures;
};

// The work of shard `shard` of `sweep`, minus the keys in `done`. Canonical order: shapes in
// sweep order, then run index, so shard k mod n gets every shape evenly. The returned units are
// in execution order: by run index, then shape, so a batch cut short has data for every shape.
std::vector<WorkUnit> plan_work(const Sweep& sweep, ShardSpec shard,
                                const std::set<RunKey>& done = {});
// Number of runs (keys) in the units.
int64_t count_runs(const std::vector<WorkUnit>& units);

// `base` with the shape and aperture of one run (everything else, seed included, unchanged).
Config run_config(const Config& base, Shape shape, double aperture);

// One finished avalanche, handed to BatchCallbacks::on_run on the worker thread that ran it. A
// run of the unclog protocol is a sequence of avalanches of one fill: on_run is called for each,
// in order, once the whole sequence is done; the last has result.sequence_end set.
struct FinishedRun {
  RunKey key;
  const Config& config;    // this run's configuration (run_config of the batch's base)
  const Packing& packing;  // the settled packing the discharge started from (bodies included)
  const RunResult& result;
};

struct BatchCallbacks {
  // Called once per run as it finishes, concurrently from the worker threads: it must be
  // thread-safe. An exception thrown here stops the batch and is rethrown by run_batch.
  std::function<void(const FinishedRun&)> on_run;
  // Polled between runs; returning true stops the batch after the runs in flight.
  std::function<bool()> stop_requested;
  // If set, asked before each run's discharge (avalanche 0 of the key) for an observer of it
  // (clogbox/state_dump.h), or nullptr; concurrently from the worker threads: be thread-safe.
  std::function<std::unique_ptr<DischargeObserver>(const RunKey&, const Config&)> observe;
};

// The threads a batch runs on for a --threads value: itself when positive, else (0: "all") the
// machine's cores, at least 1. The one rule for the batch, the study and their plans' hours.
int resolved_threads(int threads);

// Runs every unit, one world per thread (threads <= 0: resolved_threads).
// Every run uses seed derive_run_seed(base.seed, shape, run). Returns the runs completed.
int64_t run_batch(const Config& base, const std::vector<WorkUnit>& units, int threads,
                  const BatchCallbacks& callbacks);

// The final state of a finished run, rebuilt by discharging `packing` again with a Simulation
// (deterministic, so it is the run's own end state): for snapshots of clogs.
Frame replay_final_frame(const Config& config, const Packing& packing, uint64_t seed);

// What a batch directory was started with (DIR/batch.json): checked by --resume and by stats.
struct BatchManifest {
  std::string program_version;
  Config config;  // the base configuration; shape and aperture come from the sweep
  Sweep sweep;
  ShardSpec shard;
  // --precision (precision.h); off for a fixed number of runs. Its max_runs is sweep.runs.
  PrecisionRule precision = {};
  // --precision with shards: the final sizes of the points whose pilots a merge of the shards
  // held (`clogbox stats ... --out M` writes them; `batch --targets M` reads them). Derived from
  // the pilots' runs, so not compared by manifest_differences; empty for other batches.
  std::map<PointKey, int64_t> targets = {};
};
std::string manifest_to_json(const BatchManifest& manifest);
// Throws std::invalid_argument naming `source` and what is wrong (a target of a point outside
// the sweep, or outside [pilot, max-runs], included).
BatchManifest manifest_from_json(std::string_view text, const std::string& source);
// Human-readable differences ("grains: 60 vs 80", "shard: 0/3 vs 1/3"); the program version is
// not compared. Shape and aperture of the base config are ignored (the sweep decides them).
std::vector<std::string> manifest_differences(const BatchManifest& a, const BatchManifest& b,
                                              bool compare_shard = true);

}  // namespace clogbox
