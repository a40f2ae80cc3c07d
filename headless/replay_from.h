// `--from DIR --shape S --aperture D --run K [--avalanche A]` for snapshot and movie: one run of a
// batch (or reproduce) directory rebuilt from the directory's own configuration (DIR/batch.json)
// and the run's seed (derive_run_seed(base seed, S, K), as the batch derived it), then checked
// against its journal line (DIR/runs.csv): the same final state_hash, or the difference said.
#pragma once

#include <cstdio>
#include <functional>
#include <string>

#include "clogbox/journal.h"
#include "clogbox/simulation.h"
#include "commands.h"

namespace clogbox::cli {

struct FromOptions {
  std::string dir;  // empty: no --from
  int64_t run = -1;
  int avalanche = 0;
};

// --from, --run, --avalanche (the run's shape and aperture are the usual --shape / --aperture).
void add_from_flags(CLI::App& app, FromOptions& from);

struct ReplayTarget {
  Config config;  // the directory's configuration with the run's shape and aperture
  uint64_t seed = 0;
  int avalanche = 0;
  JournalRecord record;  // the run's journal line
  std::string dir;
};

// Reads DIR's batch.json and journal and finds the run. Throws UsageError (one line, naming the
// value and what is there) for a directory without them, a config flag other than --shape and
// --aperture (the configuration is the directory's), or a run the journal does not hold.
ReplayTarget resolve_from(const FromOptions& from, const ConfigOptions& flags);

// One avalanche replayed from its seed: settle, open, discharge (unclog: through the earlier
// avalanches of the fill, perturbing after each clog, to avalanche `avalanche`). `on_step`, if
// set, sees the simulation at the avalanche's start and after each of its steps, with the time
// since that avalanche began.
struct Replayed {
  RunResult result;  // of that avalanche
  Frame final_frame;
};
Replayed replay_avalanche(const Config& config, uint64_t seed, int avalanche,
                          const std::function<void(const Simulation&, double)>& on_step = {});

// Prints "replayed exactly: ..." or what differs on `out`; returns whether it was exact.
bool report_replay(const ReplayTarget& target, const RunResult& replayed, std::FILE* out);

}  // namespace clogbox::cli
