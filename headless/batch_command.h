// `clogbox batch` as a function: the options of one batch directory, the library request they
// make (clogbox/batch_directory.h) and the call that runs it (create or resume, journal,
// summaries). `study`, `validate` and `reproduce` run their batches through it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "batch_plugin.h"
#include "clogbox/batch_directory.h"
#include "clogbox/precision_rule.h"
#include "commands.h"

namespace clogbox::cli {

struct BatchOptions {
  ConfigOptions config;
  std::string shapes, apertures, out, shard = "0/1";
  int64_t runs = 1;
  int threads = 0;
  bool resume = false, quiet = false;
  std::vector<int> ns = {15, 50};
  // --precision H (not given: a fixed --runs per point), --min-runs (not given:
  // default_pilot_runs(H, max-runs), precision.h), --max-runs (not given: --runs).
  double precision = 0;
  // --targets DIR: with --precision, the final sizes a merge of the shards' pilots fixed
  // (DIR/batch.json); empty: none.
  std::string targets;
  int64_t min_runs = 0, max_runs = 0;
  bool precision_given = false, min_runs_given = false, max_runs_given = false;
  std::vector<std::shared_ptr<BatchPlugin>> plugins;
};

// The --precision rule of the options (off without --precision; min_runs defaulted), checked:
// UsageError with one line naming the bad flag. What batch_command runs with; study and validate
// call it first to refuse bad flags before they write anything.
PrecisionRule batch_precision_rule(const BatchOptions& o);

// The request of the options over `base`, the configuration the caller resolved (`origin`, its
// flags and --config file, names the file in the errors of values it set): the checks of
// `batch`'s flags, in their order, each a UsageError naming the flag. o.config is not read.
BatchRequest batch_request(const BatchOptions& o, const Config& base, const ConfigOptions& origin);

// Opens and runs the request (progress on stderr unless quiet), then prints the summary table
// on stdout. Bad input: BatchError or UsageError before anything is written. Stopped by SIGINT
// or SIGTERM: says so, then ExitStatus 128 + the signal. Returns the directory's lock, for a
// caller that writes more there.
std::shared_ptr<DirectoryLock> run_batch_request(BatchRequest request);

// Runs (or, with resume, finishes or extends to more runs) the batch in o.out: the two above
// over o.config.
void batch_command(const BatchOptions& o);

}  // namespace clogbox::cli
