// The avalanches the viewer has recorded, grouped by (shape, D) and the rest of the configuration,
// and the numbers the statistics panel shows for one group: n_s on log bins and J_N against N.
// Pure data over clogbox/statistics.h; no GL.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "clogbox/config.h"
#include "clogbox/journal.h"
#include "clogbox/simulation.h"
#include "clogbox/statistics.h"

namespace clogbox::viewer {

// Which avalanches are comparable: everything in the configuration that changes the physics
// (so the seed is left out: different seeds are the independent samples).
std::string group_key(const Config& config);
// "square, D = 3" for headings.
std::string group_label(const Config& config);

struct JPoint {
  int n = 0;
  Proportion j;
};

// One group's statistics are computed by the engine's journal_statistics() from the runs as a
// batch's journal would record them, so they are summary.csv's numbers by construction (the same
// counting of runs, the same unclog drop rule); the fields below are shortcuts into them.
struct GroupStats {
  std::string label;
  std::vector<JournalRecord> records;  // every run recorded, in order, as journal lines
  GroupStatistics stats;               // journal_statistics(records): what summary.csv would say
  int64_t runs = 0, clogs = 0, censored = 0, unsettled = 0;  // stats.summary's counts
  // Unclog protocol: the first avalanche of each fill starts from a fresh packing, not from a
  // perturbed clog, so (as the batch statistics do) it is left out of runs, n_s and J_N.
  int64_t dropped_first_of_fill = 0;
  std::vector<AvalancheSample> samples;  // stats.samples: the avalanches counted, in order
  int last_s = -1;                       // s of the most recent avalanche (-1 before any)
  bool last_censored = false;
  // Derived, recomputed on every record(): what the plots draw.
  std::vector<DistributionBin> histogram;  // log bins, normalised over all avalanches
  std::vector<JPoint> jamming;             // J_N for N = 1 .. max s + 1
  double mean_s = 0, mean_arch = 0;
};

class AvalancheLog {
 public:
  // Records one finished run of `config` (unsettled runs count as runs, not avalanches; under
  // the unclog protocol the first avalanche of a fill is dropped, as journal_statistics does).
  void record(const Config& config, const RunResult& result);
  const GroupStats* group(const Config& config) const;
  size_t group_count() const { return groups_.size(); }
  int64_t total_runs() const;      // as summary.csv counts runs (unclog: first avalanches left out)
  int64_t total_recorded() const;  // every run recorded, whatever the statistics count
  void clear() { groups_.clear(); }

 private:
  std::map<std::string, GroupStats> groups_;
};

// Bins per decade of the n_s histogram the panel draws.
inline constexpr double kHistogramBinsPerDecade = 5;

}  // namespace clogbox::viewer
