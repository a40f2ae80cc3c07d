// The files of a batch directory and the end-of-batch outputs shared by `batch` and `stats`:
//   batch.json        what the batch was started with (atomically, at start); --resume checks it
//   runs.csv          the journal, one line per finished run
//   summary.csv, distribution.csv, metadata.json   written atomically at the end
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "clogbox/batch.h"
#include "clogbox/journal.h"

namespace clogbox {

// What is wrong with a batch directory or a request for one, in one line naming the value and
// what is allowed (the flag it came from, as the command line spells it: "--resume: ..."). The
// front ends report it as a usage error (the clogbox program exits 2); nothing has been written.
struct BatchError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct BatchPaths {
  explicit BatchPaths(const std::string& dir);
  std::string dir, manifest, journal, summary, distribution, metadata;
};

// The manifest of a batch directory, or nothing if it has none. A malformed one throws BatchError.
std::optional<BatchManifest> read_manifest(const std::string& path);

// How a request's run count may differ from the one its directory's batch was started with: a
// resume may extend the batch (more runs; fewer are a difference), a plan may name any number.
enum class RunCountRule { kMayGrow, kAny };

// A directory's stored manifest against a request's, as --resume and --plan check it: throws
// BatchError "FLAG: PATH was started with another configuration (stored vs now): grains: 60 vs 61;
// ..." when they differ beyond what `runs` lets through.
void refuse_other_configuration(const std::string& flag, const std::string& path,
                                const BatchManifest& stored, const BatchManifest& now,
                                RunCountRule runs);

// A journal whose batch.json is missing cannot be checked against a request: throws BatchError
// "FLAG: JOURNAL has no MANIFEST beside it; ...".
[[noreturn]] void refuse_journal_without_manifest(const std::string& flag, const BatchPaths& paths);

// The off-screen GL backend of a command that draws pictures (metadata.json's "gl"; issue 14).
struct DrawingBackend {
  std::string backend, requested, description;  // "egl", "auto", the driver's words
};

// What metadata.json says beyond the statistics.
struct MetadataInfo {
  std::string command;                    // "batch" or "stats"
  std::optional<BatchManifest> manifest;  // the configuration and sweep, when known
  std::vector<std::string> journals;      // the journals the statistics come from
  std::vector<ShardSpec> shards;          // the shards they hold (stats of merged shards)
  int threads = 0;                        // batch only
  double wall_seconds = 0;                // batch only: this session's real time
  bool complete = true;                   // every run of the sweep is in the journals
  int64_t expected_runs = 0;
  std::optional<DrawingBackend> gl;  // when the command draws pictures
};

// Writes summary.csv, distribution.csv and metadata.json into `dir`, each atomically, and returns
// the statistics (for the table on stdout).
std::vector<GroupStatistics> write_outputs(const std::string& dir,
                                           const std::vector<JournalRecord>& records,
                                           const std::vector<int>& ns, const MetadataInfo& info);

}  // namespace clogbox
