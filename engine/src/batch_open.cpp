// open_batch: every check of a batch request, against itself and against what its directory
// already holds, before anything is written (batch_directory.h).
#include <filesystem>
#include <set>
#include <stdexcept>

#include "clogbox/batch_directory.h"
#include "clogbox/batch_targets.h"
#include "clogbox/number_format.h"
#include "clogbox/precision.h"

namespace clogbox {

namespace {

std::string joined(const std::vector<std::string>& items) {
  std::string text;
  for (const auto& item : items) text += (text.empty() ? "" : "; ") + item;
  return text;
}

// The request by itself. The command line checks its flags first, with its own words; these are
// the same rules for a caller of the library.
void check_request(const BatchRequest& r) {
  if (r.sweep.shapes.empty() || r.sweep.apertures.empty() || r.sweep.runs < 1)
    throw BatchError("the sweep has no runs: " + std::to_string(r.sweep.shapes.size()) +
                     " shapes, " + std::to_string(r.sweep.apertures.size()) + " apertures, " +
                     std::to_string(r.sweep.runs) + " runs; allowed: at least one of each");
  for (Shape shape : r.sweep.shapes)
    for (double d : r.sweep.apertures)
      if (const auto errors = validate(run_config(r.base, shape, d)); !errors.empty())
        throw BatchError(shape_name(shape) + " at D = " + format_double(d) + ": " +
                         format_errors(errors));
  if (r.shard.count < 1 || r.shard.index < 0 || r.shard.index >= r.shard.count)
    throw BatchError("--shard: " + format_shard(r.shard) + "; allowed: i/n with 0 <= i < n");
  check_ns(r.ns);
  if (!r.precision.enabled()) {
    if (!r.targets.empty()) throw BatchError("--targets: only with --precision H");
    return;
  }
  try {
    check_precision_rule(r.precision);
  } catch (const std::invalid_argument& e) {
    throw BatchError(e.what());
  }
  if (r.precision.max_runs != r.sweep.runs)
    throw BatchError("--max-runs: " + std::to_string(r.precision.max_runs) +
                     "; the precision rule's most runs per point are the sweep's runs (" +
                     std::to_string(r.sweep.runs) + ")");
}

// The final sizes that a merge of the shards' pilots fixed (WHERE/batch.json, written by
// merge_batches), after checking that the merge is of this very batch: another configuration,
// sweep or rule would have fixed other sizes.
std::map<PointKey, int64_t> read_targets(const std::string& where, const BatchManifest& manifest) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const std::string path = fs::is_directory(where, ec) ? BatchPaths(where).manifest : where;
  const auto merged = read_manifest(path);
  if (!merged)
    throw BatchError("--targets: " + where +
                     ": no batch.json there; give the directory that `clogbox stats SHARD_DIRS... "
                     "--out DIR` wrote from the shards' pilots");
  const auto diffs = manifest_differences(*merged, manifest, /*compare_shard=*/false);
  if (!diffs.empty())
    throw BatchError("--targets: " + path +
                     " is of another batch (stored vs now): " + joined(diffs));
  if (merged->targets.empty())
    throw BatchError("--targets: " + path +
                     " fixes no point's size: no pilot was complete in that merge; merge the "
                     "pilots of every shard");
  return merged->targets;
}

// A batch already in the directory: only with resume, of the same configuration (more runs
// only extend it), with a journal that reads.
void read_existing(OpenedBatch& b, const BatchPaths& paths) {
  const BatchRequest& r = b.request;
  if (!r.resume)
    throw BatchError("--out: " + r.out +
                     " already holds a batch; add --resume to finish it, or choose another "
                     "directory");
  if (!b.has_manifest) refuse_journal_without_manifest("--resume", paths);
  const auto old = read_manifest(paths.manifest);
  refuse_other_configuration("--resume", paths.manifest, *old, b.manifest, RunCountRule::kMayGrow);
  // More runs than the batch was started with extend it; the manifest then records the new count.
  b.grow_runs = old->sweep.runs < b.manifest.sweep.runs;
  // Sizes fixed under a smaller max-runs may have been clamped by it: not kept when it grows.
  if (!b.grow_runs) b.stored_targets = old->targets;
  if (b.has_journal) {
    try {
      JournalContents contents = read_journal(paths.journal, &r.base);
      b.done = std::move(contents.records);
      b.keep_bytes = contents.complete_bytes;
      b.old_columns = contents.columns < journal_columns().size() ? contents.columns : 0;
    } catch (const JournalError& e) {
      throw BatchError(std::string("--resume: ") + e.what());
    }
  }
  b.resumed = true;
}

// Journal lines outside this batch's sweep or shard would mean a foreign journal.
void refuse_foreign_lines(const OpenedBatch& b, const BatchPaths& paths) {
  std::set<RunKey> planned;
  for (const auto& u : plan_work(b.manifest.sweep, b.manifest.shard))
    for (double d : u.apertures) planned.insert({u.shape, d, u.run});
  for (const auto& r : b.done)
    if (!planned.count({r.shape, r.aperture, r.run}))
      throw BatchError("--resume: " + paths.journal + " holds run " + shape_name(r.shape) +
                       " D=" + format_double(r.aperture) + " #" + std::to_string(r.run) +
                       ", which is not in this batch's sweep and shard");
}

}  // namespace

void check_ns(const std::vector<int>& ns) {
  for (int n : ns)
    if (n < 1) throw BatchError("--N: " + std::to_string(n) + "; allowed: integers >= 1");
}

OpenedBatch open_batch(BatchRequest request) {
  check_request(request);
  OpenedBatch b;
  b.request = std::move(request);
  const BatchRequest& r = b.request;
  const BatchPaths paths(r.out);
  b.manifest = {CLOGBOX_VERSION, r.base, r.sweep, r.shard, r.precision, {}};
  namespace fs = std::filesystem;
  std::error_code ec;
  // One writer per directory: an existing one is locked before anything in it is read (a new one
  // once it is created, by run_batch_directory), and stays locked while `b` lives.
  if (fs::is_directory(r.out, ec)) b.lock = lock_directory(r.out, "batch");
  b.has_manifest = fs::exists(paths.manifest, ec);
  b.has_journal = fs::exists(paths.journal, ec);
  if (b.has_manifest || b.has_journal) read_existing(b, paths);
  // The final sizes known before any run: stored in batch.json, given by the targets, and from
  // the pilots in the journal; all must agree.
  b.manifest.targets = b.stored_targets;
  if (!r.targets.empty())
    merge_targets(b.manifest.targets, paths.manifest, read_targets(r.targets, b.manifest),
                  r.targets);
  if (r.precision.enabled()) {
    auto from_journal = precision_targets(r.precision, r.sweep, b.done);
    merge_targets(from_journal, paths.journal, b.manifest.targets, paths.manifest);
  }
  refuse_foreign_lines(b, paths);
  const BatchStartInfo info{r.out, r.base, r.sweep, r.shard, b.resumed};
  for (const auto& hook : r.hooks) hook->check(info);
  return b;
}

}  // namespace clogbox
