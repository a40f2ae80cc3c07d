// plan_batch: a batch's runs left and their cost, checked as a resume would be (run_cost.h).
#include <filesystem>

#include "clogbox/batch_files.h"
#include "clogbox/precision.h"
#include "clogbox/run_cost.h"

namespace clogbox {

std::vector<PointCost> plan_batch(const BatchRequest& r) {
  const BatchPaths paths(r.out);
  std::error_code ec;
  std::vector<JournalRecord> done;
  // Any number of runs plans: more would extend the batch, fewer are done already.
  if (const auto stored = read_manifest(paths.manifest))
    refuse_other_configuration("--out", paths.manifest, *stored,
                               {CLOGBOX_VERSION, r.base, r.sweep, r.shard, r.precision, {}},
                               RunCountRule::kAny);
  if (std::filesystem::exists(paths.journal, ec)) {
    if (!std::filesystem::exists(paths.manifest, ec))
      refuse_journal_without_manifest("--out", paths);
    try {
      done = read_journal(paths.journal, &r.base).records;
    } catch (const JournalError& e) {
      throw BatchError(std::string("--out: ") + e.what());
    }
  }
  std::vector<PointCost> costs = point_costs(done, r.sweep);
  if (r.precision.enabled()) {
    const auto targets = precision_targets(r.precision, r.sweep, done);
    for (PointCost& c : costs)
      if (const auto it = targets.find({c.shape, c.aperture}); it != targets.end())
        c.target = it->second;
  }
  return costs;
}

}  // namespace clogbox
