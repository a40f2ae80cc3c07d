// A batch directory as a library: create, resume or extend a batch in DIR (batch.json, the
// runs.csv journal, the summaries; batch_files.h), and merge the directories of a sweep's shards
// into one. The front ends (`clogbox batch`, `reproduce`, `stats`, `plot`, `study`, `validate`)
// fill a request and call these; none of them builds another's command line.
//
//   OpenedBatch batch = open_batch(request);        // every check; nothing written yet
//   BatchOutcome done = run_batch_directory(batch, stop);  // the runs, then the summaries
//
// Bad input throws BatchError (batch_files.h) before anything is written.
#pragma once

#include <cstdint>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "clogbox/batch.h"
#include "clogbox/batch_files.h"
#include "clogbox/dir_lock.h"
#include "clogbox/journal.h"
#include "clogbox/precision_rule.h"

namespace clogbox {

// What the batch is about to do, once the request is checked.
struct BatchStartInfo {
  std::string out_dir;  // the batch directory; exists when BatchHooks::start is called
  const Config& base;   // the base configuration (shape and aperture come from the sweep)
  const Sweep& sweep;
  ShardSpec shard;
  bool resumed = false;  // an existing batch resumed
};

// What a front end adds to a batch (snapshots of clogs, state dumps, its own progress lines).
class BatchHooks {
 public:
  virtual ~BatchHooks() = default;
  // Once the request is checked, before anything is written: throw BatchError (or the front
  // end's own usage error) to refuse it.
  virtual void check(const BatchStartInfo& /*info*/) {}
  // Once DIR exists, before the first run.
  virtual void start(const BatchStartInfo& /*info*/) {}
  // Every finished run (clogged or not), concurrently from the worker threads: be thread-safe.
  // run.packing is the settled packing; replay_final_frame(run.config, run.packing,
  // run.result.seed) gives the final Frame (arch included) of a clog.
  virtual void on_run(const FinishedRun& /*run*/) {}
  // Before each run's discharge, concurrently from the worker threads: an observer of it (a
  // state dump, clogbox/state_dump.h), or nullptr. It only reads: the run is the same with it.
  virtual std::unique_ptr<DischargeObserver> observer(const RunKey& /*key*/,
                                                      const Config& /*config*/) {
    return nullptr;
  }
  // After the last run, before the summary files are written.
  virtual void finish() {}
};

// How far the batch is, in runs (an unclog run, a sequence of avalanches, counts once).
class BatchProgress {
 public:
  virtual ~BatchProgress() = default;
  // Before the first run: `already` runs were done by earlier sessions; `total` counts them.
  virtual void begin(int64_t already, int64_t total) = 0;
  // The total changed (a precision rule's pilots fixed the points' final sizes).
  virtual void total_changed(int64_t total) = 0;
  virtual void run_done() = 0;  // concurrently from the worker threads
  virtual void end() = 0;       // after the last run
};

struct BatchRequest {
  std::string out;  // the batch directory (created if needed)
  Config base;      // shape and aperture come from the sweep
  Sweep sweep;
  ShardSpec shard;
  PrecisionRule precision;  // off: sweep.runs per point; on: its max_runs is sweep.runs
  // With a precision rule and shards: the final sizes a merge of the shards' pilots fixed (a
  // directory merge_batches wrote, or its batch.json); empty: none.
  std::string targets;
  bool resume = false;             // finish or extend the batch already in `out` (else refused)
  int threads = 0;                 // <= 0: every core
  std::vector<int> ns = {15, 50};  // the N of the J_N columns
  bool quiet = false;              // no notes on stderr (a journal upgraded, the pilots' sizes)
  std::vector<std::shared_ptr<BatchHooks>> hooks;
  std::shared_ptr<BatchProgress> progress;  // nullptr: none
  // Asked when metadata.json is written: the GL backend of a front end that drew pictures.
  std::function<std::optional<DrawingBackend>()> drawing_backend;
};

// A checked request and what the directory already holds. Only the lock is held: nothing is
// written until run_batch_directory.
struct OpenedBatch {
  BatchRequest request;
  BatchManifest manifest;  // what batch.json will hold (the targets known before any run)
  std::shared_ptr<DirectoryLock> lock;  // an existing directory's; a new one's once created
  std::vector<JournalRecord> done;      // the journal's lines (resume)
  uint64_t keep_bytes = 0;              // the journal up to its last complete line
  size_t old_columns = 0;  // the header's columns when the journal is of an earlier version
  bool has_manifest = false, has_journal = false, resumed = false;
  bool grow_runs = false;                      // resumed with more runs than batch.json holds
  std::map<PointKey, int64_t> stored_targets;  // batch.json's targets, when still valid
};

// Checks the request against itself (the sweep's configurations, shard, N, precision rule) and
// against the directory (without resume: no batch there; with it: batch.json of the same
// configuration, a readable journal with only this sweep's and shard's runs, targets that
// agree), then asks every hook's check. Throws BatchError; writes nothing.
OpenedBatch open_batch(BatchRequest request);

struct BatchOutcome {
  std::vector<GroupStatistics> groups;  // the summary, from the journal on disk
  bool stopped = false;                 // the stop predicate fired before the end
  size_t journal_lines = 0;             // the journal's records (runs of earlier sessions too)
  int64_t expected_runs = 0;            // the shard's runs (at max-runs where still unknown)
  bool complete = false;                // every run of the shard is in the journal
};

// Writes batch.json, runs the missing runs (a precision rule: the pilots, then the rest once
// their sizes are fixed), then summary.csv, distribution.csv and metadata.json from the whole
// journal. `stop`, polled between runs, ends the batch after the runs in flight; resuming it
// later gives the journal an uninterrupted batch would have.
BatchOutcome run_batch_directory(OpenedBatch& batch, const std::function<bool()>& stop = {});

// The journals of batch directories (or runs.csv files) merged: the shards of one sweep, or one
// batch whose summaries are recomputed (other N).
struct MergeRequest {
  std::vector<std::string> inputs;  // at least one
  // The merged batch directory to create (runs.csv sorted by key, batch.json of the whole sweep,
  // the summaries); empty: the one input directory's summaries are rewritten, or with several
  // inputs nothing is written.
  std::string out;
  std::vector<int> ns = {15, 50};
  std::FILE* notes = stderr;  // torn journals, the pilots' sizes, what is missing; nullptr: none
  std::function<std::optional<DrawingBackend>()> drawing_backend;  // as BatchRequest's
};

struct MergeOutcome {
  std::vector<GroupStatistics> groups;
  bool precision = false;  // the inputs ran under a precision rule (the table shows targets)
};

// Refuses inputs of different configurations or sweeps and runs that differ between journals
// (BatchError); a precision rule's pilots complete in the merge fix their points' sizes, kept in
// the merged batch.json for BatchRequest::targets.
MergeOutcome merge_batches(const MergeRequest& request);

// BatchError "--N: 0; allowed: integers >= 1" for the first N below 1.
void check_ns(const std::vector<int>& ns);

}  // namespace clogbox
