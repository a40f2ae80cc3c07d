// `reproduce` and `plot` run the very `batch` and `stats` subcommands (cmd_batch.cpp,
// cmd_stats.cpp) in-process, with arguments built from the preset: the same journal, resume,
// shard, manifest and summary code as a hand-written batch, with nothing copied. When cmd_batch
// exposes a function taking its options, only this file has to change.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "batch_plugin.h"

namespace clogbox::cli {

// Runs `clogbox batch ARGS...` (args without the program name and without "batch"). Parse errors
// become UsageError; UsageError and ExitStatus from the batch propagate unchanged.
void run_batch_subcommand(const std::vector<std::string>& args,
                          std::vector<std::shared_ptr<BatchPlugin>> plugins);

// Runs `clogbox stats ARGS...` the same way.
void run_stats_subcommand(const std::vector<std::string>& args);

}  // namespace clogbox::cli
