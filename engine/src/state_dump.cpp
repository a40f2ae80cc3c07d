// A discharge's states dumped as VTK files while it runs (clogbox/state_dump.h).
#include "clogbox/state_dump.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "clogbox/file_io.h"
#include "clogbox/number_format.h"

namespace clogbox {

void parse_dump_events(std::string_view text, DumpSchedule& schedule) {
  size_t start = 0;
  for (;;) {
    const size_t comma = text.find(',', start);
    const std::string_view event = text.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    if (event == "open") {
      schedule.at_open = true;
    } else if (event == "clog") {
      schedule.at_clog = true;
    } else if (event == "end") {
      schedule.at_end = true;
    } else {
      throw std::invalid_argument(
          (event.empty() ? std::string("an empty event in '") + std::string(text) + "'"
                         : "unknown event '" + std::string(event) + "'") +
          "; allowed: " + kDumpEventNames + ", comma-separated");
    }
    if (comma == std::string_view::npos) return;
    start = comma + 1;
  }
}

std::string dump_directory_name(Shape shape, double aperture, int64_t run) {
  return shape_name(shape) + "_D" + format_double(aperture) + "_run" + std::to_string(run);
}

StateDump::StateDump(std::string dir, DumpSchedule schedule)
    : dir_(std::move(dir)), schedule_(schedule) {}

void StateDump::started(const Simulation& sim) {
  if (!walls_written_) {  // the walls of the discharge: base open, box where it stands
    // Made here, not before: a packing that never settled is never discharged and leaves no
    // empty directory behind.
    std::error_code ec;
    std::filesystem::create_directories(dir_, ec);
    if (ec) throw std::runtime_error(dir_ + ": cannot create the dump directory: " + ec.message());
    write_file_atomically(dir_ + "/walls.vtp", walls_vtp(sim.frame()));
    walls_written_ = true;
  }
  if (schedule_.at_open || (schedule_.every > 0 && step_ % schedule_.every == 0)) write_frame(sim);
}

void StateDump::stepped(const Simulation& sim) {
  ++step_;
  const Phase phase = sim.phase();
  if ((schedule_.every > 0 && step_ % schedule_.every == 0) ||
      (schedule_.at_clog && phase == Phase::kClogged) ||
      (schedule_.at_end && phase_is_final(phase)))
    write_frame(sim);
}

void StateDump::finished(const Simulation& /*sim*/) {
  write_file_atomically(dir_ + "/states.pvd", pvd_collection(frames_));
}

void StateDump::write_frame(const Simulation& sim) {
  char name[40];
  std::snprintf(name, sizeof name, "step_%08lld.vtp", static_cast<long long>(step_));
  // One file per instant: under unclog a restart comes at the clog's own step; the clog's frame
  // (its arch flagged) is the one kept.
  if (!frames_.empty() && frames_.back().file == name) return;
  VtkFrameFacts facts;
  facts.step = step_;
  facts.time = static_cast<double>(step_) * sim.config().dt();
  facts.grain_size = sim.config().grain_size;
  write_file_atomically(dir_ + "/" + name, grains_vtp(sim.frame(), facts));
  frames_.push_back({facts.time, name});
}

}  // namespace clogbox
