// State dumps: the grains of a discharge written as VTK XML files (clogbox/vtk_files.h) while it
// runs, for ParaView. A StateDump is a DischargeObserver: give it to discharge_packing() or
// discharge_sequence() (a batch hands one per run through BatchCallbacks::observe). It only reads
// the Simulation's Frame, so the avalanche is the same, bit for bit, with or without it.
//
// One directory per dump: walls.vtp, one step_<step>.vtp per dumped instant (the step counted
// from the aperture's first opening, eight digits or more) and states.pvd, the time series of the
// frames (timestep = simulated s since the first opening), written when the discharge ends.
// Every file is written atomically (a temporary name, then a rename).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "clogbox/config.h"
#include "clogbox/simulation.h"
#include "clogbox/vtk_files.h"

namespace clogbox {

// When to dump. Under the unclog protocol "open" is also each restart after a perturbation, and
// "clog" each avalanche's clog; steps and times run on over the whole sequence.
struct DumpSchedule {
  int64_t every = 0;     // every K steps from the opening (0: none)
  bool at_open = false;  // the instant the aperture opens
  bool at_clog = false;  // the clog rule has fired with an arch (the arch's grains flagged)
  bool at_end = false;   // the avalanche's end, whatever the verdict
  bool any() const { return every > 0 || at_open || at_clog || at_end; }
};

// The events of --dump-at: "open", "clog", "end", comma-separated, added to `schedule`. Throws
// std::invalid_argument naming the unknown or empty event and the allowed ones.
void parse_dump_events(std::string_view text, DumpSchedule& schedule);
inline constexpr const char* kDumpEventNames = "open, clog, end";

// The name of a batch run's dump directory: "<shape>_D<aperture>_run<run>", e.g.
// "square_D3.5_run0" (the aperture as the journal writes it).
std::string dump_directory_name(Shape shape, double aperture, int64_t run);

class StateDump : public DischargeObserver {
 public:
  // `dir` is created (with its parents) at the opening if need be; files already there under the
  // dump's names are replaced.
  StateDump(std::string dir, DumpSchedule schedule);
  void started(const Simulation& sim) override;
  void stepped(const Simulation& sim) override;
  void finished(const Simulation& sim) override;

  const std::vector<PvdEntry>& frames() const { return frames_; }  // written so far
  const std::string& dir() const { return dir_; }

 private:
  void write_frame(const Simulation& sim);

  std::string dir_;
  DumpSchedule schedule_;
  int64_t step_ = 0;  // steps since the first opening
  bool walls_written_ = false;
  std::vector<PvdEntry> frames_;
};

}  // namespace clogbox
