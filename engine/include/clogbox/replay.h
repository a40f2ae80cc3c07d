// One run of a batch (or reproduce) directory shown again: the directory's own configuration
// (DIR/batch.json) with the run's shape and aperture, the run's seed as the batch derived it
// (derive_run_seed(base seed, shape, run)), the avalanche replayed from that seed, and its final
// state compared with the run's journal line (DIR/runs.csv). Shared by the command line
// (snapshot/movie --from) and the viewer (--replay), so both replay and judge the same way.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "clogbox/batch.h"
#include "clogbox/journal.h"
#include "clogbox/simulation.h"

namespace clogbox {

// A directory or a run that cannot be replayed: one line naming the value and what is there.
class ReplayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ReplayDirectory {
  std::string dir, manifest_path, journal_path;
  BatchManifest manifest;
  std::vector<JournalRecord> records;  // the journal's lines, in file order
};

// Reads DIR/batch.json and DIR/runs.csv. Throws ReplayError for a path that is not a directory,
// a directory without either file, or a malformed one.
ReplayDirectory open_replay_directory(const std::string& dir);

struct ReplayTarget {
  Config config;  // the directory's configuration with the run's shape and aperture
  uint64_t seed = 0;
  int avalanche = 0;
  JournalRecord record;  // the run's journal line
  std::string dir;
};

// The target of one of the directory's journal lines. Throws ReplayError when the configuration
// it gives does not validate.
ReplayTarget replay_target(const ReplayDirectory& d, const JournalRecord& record);
// The journal line of (shape, aperture, run, avalanche); throws ReplayError naming the run and
// how far the directory's runs at that point go when the journal has no such line.
ReplayTarget find_replay_target(const ReplayDirectory& d, Shape shape, double aperture, int64_t run,
                                int avalanche);

// The simulation at the start of avalanche `avalanche` of the run: settled from the seed and
// opened; under the unclog protocol the earlier avalanches of the fill run to their clog and are
// perturbed, exactly as the batch did. `reached` is false when the fill ended before (it did not
// settle, or its sequence was shorter): the simulation is then at that final state.
struct ReplayStart {
  std::unique_ptr<Simulation> sim;
  bool reached = false;
};
ReplayStart begin_replay(const Config& config, uint64_t seed, int avalanche);

// The result a replayed simulation ends with: the avalanche's own under the unclog protocol.
const RunResult& replay_result(const Simulation& sim);

// One avalanche replayed to its end. `on_step`, if set, sees the simulation at the avalanche's
// start and after each of its steps, with the time since that avalanche began.
struct Replayed {
  RunResult result;
  Frame final_frame;
};
Replayed replay_avalanche(const Config& config, uint64_t seed, int avalanche,
                          const std::function<void(const Simulation&, double)>& on_step = {});

// "replayed exactly: square at D = 3 run 2: clogged, s = 17, state_hash ..." or what differs
// from the journal line and why that can happen (another build or machine).
struct ReplayVerdict {
  bool exact = false;
  std::string line;
};
ReplayVerdict compare_replay(const ReplayTarget& target, const RunResult& replayed);

}  // namespace clogbox
