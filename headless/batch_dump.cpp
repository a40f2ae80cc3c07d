// `batch --dump DIR`: a StateDump (clogbox/state_dump.h) of every run, each in its own
// subdirectory DIR/<shape>_D<aperture>_run<run> (dump_directory_name), made at the run's opening.
// The engine does the writing; this plugin only checks the flags and names the directories.
#include <filesystem>

#include "batch_plugin.h"
#include "commands.h"
#include "dump_flags.h"

namespace clogbox::cli {

namespace {

class DumpBatchPlugin final : public BatchPlugin {
 public:
  void add_flags(CLI::App& batch) override {
    add_dump_flags(batch, options_,
                   "one subdirectory per run, <shape>_D<aperture>_run<run>, each with its "
                   "step_<step>.vtp frames");
  }
  void check(const BatchStartInfo& info) override {
    schedule_ = dump_schedule(options_);
    if (!schedule_.any()) return;
    // A resumed batch's directory holds the runs done before; a run cut short is dumped again
    // over its own files (the same frames: runs are deterministic).
    check_dump_directory(options_.dir, info.resumed);
  }
  void start(const BatchStartInfo&) override {
    if (schedule_.any()) create_dump_directory(options_.dir);
  }
  std::unique_ptr<DischargeObserver> observer(const RunKey& key, const Config&) override {
    if (!schedule_.any()) return nullptr;
    const std::filesystem::path dir =
        std::filesystem::path(options_.dir) / dump_directory_name(key.shape, key.aperture, key.run);
    return std::make_unique<StateDump>(dir.string(), schedule_);
  }

 private:
  DumpOptions options_;
  DumpSchedule schedule_;
};

}  // namespace

std::shared_ptr<BatchPlugin> make_dump_batch_plugin() {
  return std::make_shared<DumpBatchPlugin>();
}

}  // namespace clogbox::cli
