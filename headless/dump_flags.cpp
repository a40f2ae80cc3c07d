// The state-dump flags of `run` and `batch`, and the checks of their values (dump_flags.h).
#include "dump_flags.h"

#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "commands.h"

namespace clogbox::cli {

namespace fs = std::filesystem;

void add_dump_flags(CLI::App& app, DumpOptions& o, const std::string& what) {
  app.add_option("--dump", o.dir,
                 "write the grains' states as VTK XML files (ParaView) into DIR: " + what +
                     ", walls.vtp and states.pvd (docs/cli.md, \"State dumps\")")
      ->type_name("DIR")
      ->group("State dumps");
  app.add_option("--dump-every", o.every, "with --dump: a frame every K steps from the opening")
      ->type_name("K")
      ->check(integer_in(1, INT64_MAX))
      ->group("State dumps");
  app.add_option_function<std::string>(
         "--dump-at",
         [&o](const std::string& text) {
           o.at = text;
           o.at_given = true;
         },
         std::string("with --dump: frames at these events (") + kDumpEventNames +
             ", comma-separated) [default: open,clog without --dump-every]")
      ->type_name("EVENTS")
      ->group("State dumps");
}

DumpSchedule dump_schedule(const DumpOptions& o) {
  DumpSchedule schedule;
  if (o.dir.empty()) {
    if (o.every > 0) throw UsageError("--dump-every: only with --dump DIR");
    if (o.at_given) throw UsageError("--dump-at: only with --dump DIR");
    return schedule;
  }
  schedule.every = o.every;
  if (o.at_given) {
    try {
      parse_dump_events(o.at, schedule);
    } catch (const std::invalid_argument& e) {
      throw UsageError("--dump-at: " + std::string(e.what()));
    }
  } else if (o.every == 0) {
    schedule.at_open = schedule.at_clog = true;
  }
  return schedule;
}

void check_dump_directory(const std::string& dir, bool may_hold_files) {
  std::error_code ec;
  const fs::file_status status = fs::status(dir, ec);
  if (!fs::exists(status)) return;
  if (!fs::is_directory(status))
    throw UsageError("--dump: " + dir + " exists and is not a directory; give a directory");
  if (!may_hold_files && !fs::is_empty(dir, ec))
    throw UsageError("--dump: " + dir +
                     " is not empty; give a new or empty directory (another dump's frames would "
                     "mix with this one's)");
}

void create_dump_directory(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw UsageError("--dump: cannot create " + dir + ": " + ec.message());
}

}  // namespace clogbox::cli
