// Extensions of `clogbox batch` that live in other files (the snapshots of `--snapshots K`, the
// state dumps of `--dump DIR`): the library's hooks of a batch (clogbox/batch_directory.h) that
// also add their own flags to the batch subcommand. main.cpp creates them and hands them to
// add_batch_command().
#pragma once

#include <CLI/CLI.hpp>

#include "clogbox/batch_directory.h"

namespace clogbox::cli {

class BatchPlugin : public BatchHooks {
 public:
  // Add this plugin's flags to the batch subcommand (e.g. --snapshots K). check() then refuses
  // bad values with UsageError, before anything is written.
  virtual void add_flags(CLI::App& batch) = 0;
};

}  // namespace clogbox::cli
