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
  if (const auto stored = read_manifest(paths.manifest)) {
    BatchManifest now{CLOGBOX_VERSION, r.base, r.sweep, r.shard, r.precision, {}};
    BatchManifest compared = *stored;
    // Any number of runs plans: more would extend the batch, fewer are done already.
    compared.sweep.runs = now.sweep.runs;
    std::string diffs;
    for (const std::string& d : manifest_differences(compared, now))
      diffs += (diffs.empty() ? "" : "; ") + d;
    if (!diffs.empty())
      throw BatchError("--out: " + paths.manifest +
                       " was started with another configuration (stored vs now): " + diffs);
  }
  if (std::filesystem::exists(paths.journal, ec)) {
    if (!std::filesystem::exists(paths.manifest, ec))
      throw BatchError("--out: " + paths.journal + " has no " + paths.manifest +
                       " beside it; cannot check it belongs to this configuration");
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
