// run_batch_directory: an opened batch's files written, its runs run (in two stages under a
// precision rule), and its summaries made from the journal (batch_directory.h).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <set>

#include "clogbox/batch_directory.h"
#include "clogbox/batch_targets.h"
#include "clogbox/file_io.h"
#include "clogbox/precision.h"

namespace clogbox {

namespace {

// The runs (avalanche 0 keys) that are done: for unclog, only those whose whole sequence of
// avalanches is in the journal. A sequence cut short by a kill is run again; being
// deterministic, it gives the same avalanches, and the lines already written are not repeated.
std::set<RunKey> keys_of(const std::vector<JournalRecord>& records) {
  std::set<RunKey> keys;
  for (const auto& r : records)
    if (r.sequence_end) keys.insert({r.shape, r.aperture, r.run});
  return keys;
}

// Every hook's observer of one run as one (nullptr when none observes).
class Observers : public DischargeObserver {
 public:
  std::vector<std::unique_ptr<DischargeObserver>> list;
  void started(const Simulation& sim) override {
    for (auto& o : list) o->started(sim);
  }
  void stepped(const Simulation& sim) override {
    for (auto& o : list) o->stepped(sim);
  }
  void finished(const Simulation& sim) override {
    for (auto& o : list) o->finished(sim);
  }
};

std::unique_ptr<DischargeObserver> observe_run(const BatchRequest& r, const RunKey& key,
                                               const Config& config) {
  auto all = std::make_unique<Observers>();
  for (const auto& hook : r.hooks)
    if (auto observer = hook->observer(key, config)) all->list.push_back(std::move(observer));
  if (all->list.empty()) return nullptr;
  if (all->list.size() == 1) return std::move(all->list.front());
  return all;
}

// From here on files are written: the directory, its lock, batch.json, the journal's header.
std::unique_ptr<JournalWriter> start_files(OpenedBatch& b, const BatchPaths& paths) {
  const BatchRequest& r = b.request;
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(r.out, ec);
  if (ec) throw BatchError("--out: cannot create " + r.out + ": " + ec.message());
  if (!b.lock) {
    b.lock = lock_directory(r.out, "batch");
    if (fs::exists(paths.manifest, ec) || fs::exists(paths.journal, ec))
      throw BatchError("--out: another process started a batch in " + r.out +
                       " meanwhile; add --resume to finish it, or choose another directory");
  }
  if (!b.has_manifest || b.grow_runs || b.manifest.targets != b.stored_targets)
    write_file_atomically(paths.manifest, manifest_to_json(b.manifest));
  if (b.old_columns > 0) {
    // New lines must match the header: the journal gets the current one first (docs/cli.md).
    b.keep_bytes = upgrade_journal(paths.journal, b.done);
    if (!r.quiet)
      std::fprintf(stderr,
                   "clogbox batch: %s had the header of an earlier version (%zu columns): "
                   "rewritten with the current one (%zu), the new columns of its %zu runs empty "
                   "(unknown)\n",
                   paths.journal.c_str(), b.old_columns, journal_columns().size(), b.done.size());
  }
  return std::make_unique<JournalWriter>(paths.journal, !b.has_journal, b.keep_bytes);
}

// The runs: every unit still to run; under a precision rule, once the pilots are done, the rest
// of each point up to the size its pilot fixed. Returns the targets known at the end.
std::map<PointKey, int64_t> run_stages(OpenedBatch& b, const BatchPaths& paths, int threads,
                                       const BatchCallbacks& callbacks,
                                       const std::function<bool()>& stopped) {
  const BatchRequest& r = b.request;
  const size_t points = r.sweep.shapes.size() * r.sweep.apertures.size();
  // Points whose pilot is unfinished count at max-runs until their size is fixed.
  auto targets = known_targets(b.manifest, b.done);
  if (r.progress)
    r.progress->begin(static_cast<int64_t>(keys_of(b.done).size()),
                      planned_runs(b.manifest, targets));
  run_batch(r.base, units_to_run(b.manifest, b.done), threads, callbacks);
  if (r.precision.enabled() && !stopped() && targets.size() < points) {
    // Stage 2: the pilots are done (none can be missing unless stopped), so every point's final
    // size is now fixed, from the journal as it is on disk.
    const auto records = read_journal(paths.journal).records;
    const auto fixed = precision_targets(r.precision, r.sweep, records);
    if (!r.quiet)
      std::fputs(target_lines("batch", r.precision, targets, fixed, records).c_str(), stderr);
    targets = known_targets(b.manifest, records);
    if (r.progress) r.progress->total_changed(planned_runs(b.manifest, targets));
    run_batch(r.base, units_to_run(b.manifest, records), threads, callbacks);
  }
  if (r.precision.enabled() && r.shard.count > 1 && !stopped() && targets.size() < points &&
      !r.quiet)
    // A shard holds only its share of each pilot: the sizes come from a merge of all shards.
    std::fprintf(stderr,
                 "clogbox batch: shard %s has run its share of the pilots (%zu of %zu points' "
                 "sizes known); merge the shards with `clogbox stats SHARD_DIRS... --out M`, then "
                 "finish this shard with the same command and --resume --targets M\n",
                 format_shard(r.shard).c_str(), targets.size(), points);
  return targets;
}

// The outputs come from the journal as it is on disk: runs of earlier sessions included.
BatchOutcome write_summaries(const OpenedBatch& b, const BatchPaths& paths, int threads,
                             double wall_seconds) {
  const BatchRequest& r = b.request;
  const JournalContents contents = read_journal(paths.journal);
  MetadataInfo meta;
  meta.command = "batch";
  meta.manifest = b.manifest;
  meta.journals = {paths.journal};
  meta.shards = {r.shard};
  meta.threads = threads;
  meta.wall_seconds = wall_seconds;
  const auto targets = known_targets(b.manifest, contents.records);
  meta.expected_runs = planned_runs(b.manifest, targets);
  meta.complete = static_cast<int64_t>(keys_of(contents.records).size()) == meta.expected_runs &&
                  targets.size() == r.sweep.shapes.size() * r.sweep.apertures.size();
  if (r.drawing_backend) meta.gl = r.drawing_backend();
  BatchOutcome out;
  out.groups = write_outputs(r.out, contents.records, r.ns, meta);
  out.journal_lines = contents.records.size();
  out.expected_runs = meta.expected_runs;
  out.complete = meta.complete;
  return out;
}

}  // namespace

BatchOutcome run_batch_directory(OpenedBatch& b, const std::function<bool()>& stop) {
  const BatchRequest& r = b.request;
  const BatchPaths paths(r.out);
  const auto journal = start_files(b, paths);
  const BatchStartInfo info{r.out, r.base, r.sweep, r.shard, b.resumed};
  for (const auto& hook : r.hooks) hook->start(info);

  const int threads = resolved_threads(r.threads);
  const auto t0 = std::chrono::steady_clock::now();
  const std::function<bool()> stopped = [&stop] { return stop && stop(); };
  std::set<RunKey> written;
  for (const auto& record : b.done) written.insert(record.key());
  BatchCallbacks callbacks;
  callbacks.on_run = [&](const FinishedRun& run) {
    if (written.count(run.key)) return;  // re-run of an unfinished unclog sequence (read-only)
    journal->append(make_journal_record(run.key, run.result));
    for (const auto& hook : r.hooks) hook->on_run(run);
    if (run.result.sequence_end && r.progress) r.progress->run_done();  // runs, not avalanches
  };
  callbacks.stop_requested = stopped;
  callbacks.observe = [&r](const RunKey& key, const Config& config) {
    return observe_run(r, key, config);
  };
  run_stages(b, paths, threads, callbacks, stopped);
  if (r.progress) r.progress->end();
  for (const auto& hook : r.hooks) hook->finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  BatchOutcome out = write_summaries(b, paths, threads, wall);
  out.stopped = stopped();
  return out;
}

}  // namespace clogbox
