// `--from DIR --shape S --aperture D --run K [--avalanche A]` for snapshot and movie: one run of a
// batch (or reproduce) directory rebuilt from the directory's own configuration (DIR/batch.json)
// and the run's seed (derive_run_seed(base seed, S, K), as the batch derived it), then checked
// against its journal line (DIR/runs.csv): the same final state_hash, or the difference said.
#pragma once

#include <cstdio>
#include <string>

#include "clogbox/replay.h"
#include "commands.h"

namespace clogbox::cli {

struct FromOptions {
  std::string dir;  // empty: no --from
  int64_t run = -1;
  int avalanche = 0;
};

// --from, --run, --avalanche (the run's shape and aperture are the usual --shape / --aperture).
void add_from_flags(CLI::App& app, FromOptions& from);

// Reads DIR's batch.json and journal and finds the run (clogbox/replay.h). Throws UsageError (one
// line, naming the value and what is there) for a directory without them, a config flag other
// than --shape and --aperture (the configuration is the directory's), or a run the journal does
// not hold.
ReplayTarget resolve_from(const FromOptions& from, const ConfigOptions& flags);

// The replay itself is the engine's: replay_avalanche() and compare_replay() (clogbox/replay.h).
// Prints compare_replay()'s line ("replayed exactly: ..." or what differs) on `out`; returns
// whether it was exact.
bool report_replay(const ReplayTarget& target, const RunResult& replayed, std::FILE* out);

}  // namespace clogbox::cli
