// A small batch directory written through the engine's API, as `clogbox batch` writes one:
// DIR/batch.json (the manifest) and DIR/runs.csv (one journal line per run), for the replay tests.
#pragma once

#include <filesystem>
#include <string>

#include "clogbox/batch.h"
#include "clogbox/file_io.h"
#include "clogbox/journal.h"
#include "test_helpers.h"

// Runs `runs` runs of every shape at `aperture` from small_silo's configuration (or `base`).
inline void write_replay_batch(const std::string& dir, const clogbox::Sweep& sweep,
                               const clogbox::Config& base) {
  using namespace clogbox;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  BatchManifest manifest;
  manifest.program_version = "test";
  manifest.config = base;
  manifest.sweep = sweep;
  write_file_atomically(dir + "/batch.json", manifest_to_json(manifest));
  JournalWriter journal(dir + "/runs.csv", /*create=*/true);
  BatchCallbacks cb;
  cb.on_run = [&](const FinishedRun& run) {
    journal.append(make_journal_record(run.key, run.result));
  };
  run_batch(base, plan_work(sweep, {0, 1}), 2, cb);
}
