// Extensions of `clogbox batch` that live in other files (the snapshots of `--snapshots K`, the
// state dumps of `--dump DIR`):
// they add their own flags to the batch subcommand and see every finished run. main.cpp creates
// them and hands them to add_batch_command().
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "clogbox/batch.h"

namespace clogbox::cli {

// What the batch is about to do, once the flags are parsed and the configuration is valid.
struct BatchStartInfo {
  std::string out_dir;  // DIR of --out; exists when start() is called
  const Config& base;   // the base configuration (shape and aperture come from the sweep)
  const Sweep& sweep;
  ShardSpec shard;
  bool resumed = false;  // --resume on an existing batch
};

class BatchPlugin {
 public:
  virtual ~BatchPlugin() = default;
  // Add this plugin's flags to the batch subcommand (e.g. --snapshots K).
  virtual void add_flags(CLI::App& batch) = 0;
  // After parsing, before anything is written: throw UsageError for bad flag values.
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

}  // namespace clogbox::cli
