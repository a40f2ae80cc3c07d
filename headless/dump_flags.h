// --dump DIR, --dump-every K, --dump-at EVENTS: the flags of the state dumps of `run` and
// `batch` (clogbox/state_dump.h writes them; this is only the command line around it).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <memory>
#include <string>

#include "clogbox/state_dump.h"

namespace clogbox::cli {

struct DumpOptions {
  std::string dir;    // --dump; empty: no dump
  int64_t every = 0;  // --dump-every; 0: not given
  std::string at;     // --dump-at; empty: not given
  bool at_given = false;
};

// `what` says where the files go ("the frames" for run, "one subdirectory per run" for batch).
void add_dump_flags(CLI::App& app, DumpOptions& o, const std::string& what);

// The schedule of the flags; throws UsageError for an unknown --dump-at event, or --dump-every /
// --dump-at without --dump. Without --dump-every and --dump-at it is "open,clog".
DumpSchedule dump_schedule(const DumpOptions& o);

// Throws UsageError when --dump's DIR cannot take a dump: a path that is not a directory, or
// (unless `may_hold_files`, as a resumed batch's does) a directory that is not empty, whose old
// frames would mix with the new ones.
void check_dump_directory(const std::string& dir, bool may_hold_files);

// Creates DIR (and its parents) before the simulation, so a path that cannot be made costs
// nothing; throws UsageError if it cannot.
void create_dump_directory(const std::string& dir);

}  // namespace clogbox::cli
