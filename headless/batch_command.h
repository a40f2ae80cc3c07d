// What the front ends that run a batch directory (clogbox/batch_directory.h) share: `batch`,
// `reproduce`, `study` and `validate` fill a BatchRequest and run it here, with the program's
// progress bar, signal handlers and summary table. `batch` and `reproduce` make theirs from
// `batch`'s own flags (BatchOptions); `study` and `validate` fill theirs field by field, with the
// precision rule of their flags (precision_rule) and their sweep checked (check_sweep).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "batch_plugin.h"
#include "clogbox/batch_directory.h"
#include "clogbox/precision_rule.h"
#include "commands.h"

namespace clogbox::cli {

// The flags of a precision rule as given (nothing: not given).
struct PrecisionFlags {
  std::optional<double> precision;  // --precision H; without it a fixed number of runs per point
  std::optional<int64_t> min_runs;  // --min-runs (not given: default_pilot_runs(H, max-runs))
  std::optional<int64_t> max_runs;  // --max-runs (not given: the sweep's runs)
  bool targets = false;             // --targets DIR given
};

// The rule of the flags for a sweep of `runs` per point over the J_N of `ns` (off without
// --precision), checked: UsageError with one line naming the bad flag. Under a rule the sweep
// runs rule.max_runs per point at most (BatchRequest::sweep.runs).
PrecisionRule precision_rule(const PrecisionFlags& flags, int64_t runs, const std::vector<int>& ns);

// Every (shape, D) configuration of the sweep over `base`: UsageError "square at D = 9: ..." for
// the first invalid one (a value `origin`'s --config file set names the file).
void check_sweep(const Config& base, const Sweep& sweep, const ConfigOptions& origin);

// The flags of `clogbox batch`, as typed.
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

// The request of the options over `base`, the configuration the caller resolved (`origin`, its
// flags and --config file, names the file in the errors of values it set): the checks of
// `batch`'s flags, in their order, each a UsageError naming the flag. o.config is not read.
BatchRequest batch_request(const BatchOptions& o, const Config& base, const ConfigOptions& origin);

// Opens and runs the request (progress on stderr unless quiet), then prints the summary table
// on stdout. Bad input: BatchError or UsageError before anything is written. Stopped by SIGINT
// or SIGTERM: says so, then ExitStatus 128 + the signal. Returns the directory's lock, for a
// caller that writes more there.
std::shared_ptr<DirectoryLock> run_batch_request(BatchRequest request);

}  // namespace clogbox::cli
