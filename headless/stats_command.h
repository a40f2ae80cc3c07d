// `clogbox stats` as a function: the journals of batch directories merged (merge_batches,
// clogbox/batch_directory.h), then the summary table on stdout. `plot` merges shards through it.
#pragma once

#include <string>
#include <vector>

namespace clogbox::cli {

struct StatsOptions {
  std::vector<std::string> inputs;  // batch directories or runs.csv files
  std::vector<int> ns = {15, 50};
  std::string out;  // the merged directory to create; empty: see MergeRequest::out
};

// Throws UsageError without inputs, BatchError on inputs that do not merge.
void stats_command(const StatsOptions& o);

}  // namespace clogbox::cli
