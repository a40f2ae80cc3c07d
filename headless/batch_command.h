// What the front ends that run a batch directory (clogbox/batch_directory.h) share: `batch`,
// `reproduce`, `study` and `validate` fill a BatchRequest and run it here, with the program's
// progress bar, signal handlers and summary table. Each fills its request field by field, with the
// precision rule of its flags (precision_rule) and its sweep checked (check_sweep).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "clogbox/batch_directory.h"
#include "clogbox/precision_rule.h"
#include "commands.h"
#include "precision_flags.h"

namespace clogbox::cli {

// Every (shape, D) configuration of the sweep over `base`: UsageError "square at D = 9: ..." for
// the first invalid one (a value `origin`'s --config file set names the file).
void check_sweep(const Config& base, const Sweep& sweep, const ConfigOptions& origin);

// Opens and runs the request (progress on stderr unless quiet), then prints the summary table
// on stdout. Bad input: BatchError or UsageError before anything is written. Stopped by SIGINT
// or SIGTERM: says so, then ExitStatus 128 + the signal. Returns the directory's lock, for a
// caller that writes more there.
std::shared_ptr<DirectoryLock> run_batch_request(BatchRequest request);

}  // namespace clogbox::cli
