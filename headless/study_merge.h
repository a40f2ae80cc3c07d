// `clogbox study FILE --merge SHARD_DIR... --out DIR`: the shards of a study (each written by
// `clogbox study FILE --shard i/n`) merged into one study directory, arm by arm and sweep by sweep.
#pragma once

#include <string>
#include <vector>

#include "clogbox/study.h"

namespace clogbox::cli {

struct StudyMerge {
  std::string study_text;           // the study file as read: every shard must hold the same
  std::vector<std::string> inputs;  // the shards' study directories
  std::string out;                  // the merged study directory to create (absent or empty)
  std::vector<int> ns;
  bool quiet = false;  // no notes on stderr
};

// Each chosen arm's batch over each chosen sweep it runs, merged from the shards that hold it
// (merge_batches: the same journal as one unsharded batch, and a batch.json of the whole sweep,
// so `study --resume` goes on from it). UsageError, before anything is written, for an input that
// is not a study directory of this file or an `out` that holds anything; BatchError for batches
// that do not merge (other configurations, runs that differ).
void merge_study(const StudyMerge& merge, const std::vector<const StudyArm*>& arms,
                 const std::vector<const StudySweep*>& sweeps);

}  // namespace clogbox::cli
