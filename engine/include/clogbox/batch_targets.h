// `clogbox batch --precision H`: what to run and what to report, from the batch's manifest and
// the journal (the rule itself is the engine's, clogbox/precision.h). A fixed-size batch goes
// through the same calls, with every point's target the sweep's runs.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "clogbox/batch.h"
#include "clogbox/journal.h"
#include "clogbox/precision.h"

namespace clogbox {

// The final size of every point whose size is known: the sweep's runs without --precision; with
// it, the points whose pilot is all in `records`, and those the manifest's targets fix (the
// sizes a merge of shards fixed; see merge_targets for the check that the two agree).
std::map<PointKey, int64_t> known_targets(const BatchManifest& manifest,
                                          const std::vector<JournalRecord>& records);

// `into` with the targets of `more` added. A point in both with another size throws BatchError
// naming it and the two sources: "disk D=2.5: 11 runs in A vs 12 in B" (the sizes are fixed from
// the same pilot runs, so they can differ only if the journals or manifests were edited).
void merge_targets(std::map<PointKey, int64_t>& into, const std::string& into_source,
                   const std::map<PointKey, int64_t>& more, const std::string& more_source);

// The work units still to run in the manifest's shard, minus the runs in `records`.
std::vector<WorkUnit> units_to_run(const BatchManifest& manifest,
                                   const std::vector<JournalRecord>& records);

// Runs the shard plans in all: each point's target where known, max-runs where not (an upper
// bound until the pilots finish).
int64_t planned_runs(const BatchManifest& manifest, const std::map<PointKey, int64_t>& targets);

// Fills GroupStatistics::runs_target from `targets` (0 where unknown).
void set_runs_targets(std::vector<GroupStatistics>& groups,
                      const std::map<PointKey, int64_t>& targets);

// One line per point whose target is in `fresh` (sizes computed from the pilots in `records`) but
// not in `before`, for stderr: the pilot's J_N with their intervals and the size they fix, e.g.
// "clogbox batch: precision +-0.05: disk D=3: pilot of 20 runs, J_15 0.950 [0.764,0.991] -> 120
// runs" (`command` is "batch" or "stats").
std::string target_lines(const std::string& command, const PrecisionRule& rule,
                         const std::map<PointKey, int64_t>& before,
                         const std::map<PointKey, int64_t>& fresh,
                         const std::vector<JournalRecord>& records);

}  // namespace clogbox
