// What the status panel says about the silo: the phase in the words, the clock against the
// clog timeout, the flow, and the verdict line. A plain struct made from a Session, so the runner
// thread can hand a copy to the UI and the tests can check the wording.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "clogbox/frame.h"
#include "clogbox/simulation.h"

namespace clogbox::viewer {

class Session;

// A discharge counts as "waiting for the clog rule" once no grain has passed for this fraction of
// the clog timeout: before that the flow is just between two grains.
inline constexpr double kWaitingFraction = 0.1;

// "filling", "settling", "settled: ready to open", "discharging", "waiting for the clog rule",
// "clogged", "discharged", "unsettled", "timed out", "no silo".
std::string phase_label(Phase phase, double since_last_pass, double clog_timeout);
// Tap protocol: "tapping (k/K)" during tap k of K, "settling (after tap k/K)" between taps.
std::string tapping_label(Phase phase, int taps_done, int taps);
// "clogged after 37 grains, arch of 5 grains", "discharged: at least 120 grains passed, ..." etc.
std::string verdict_line(const RunResult& result);
std::string transient_line(int transient_arches, bool arch_standing);

struct Status {
  bool has_silo = false;
  Phase phase = Phase::kEmpty;
  std::string phase_text;
  double time = 0;             // simulated s (since opening, or since the fill before it)
  double since_last_pass = 0;  // s, meaningful while discharging
  double clog_timeout = 0;
  int passed = 0, in_silo = 0, total = 0;
  double flow_rate = 0;         // grains/s since opening
  double recent_flow_rate = 0;  // grains/s over the last Session::kFlowWindow
  int64_t step_count = 0;
  // Arches that formed and broke in this avalanche (docs/physics.md, "Transient arches"), and
  // the line saying so: "transient arches: 2 formed and broke (one standing now)".
  int transient_arches = 0;
  bool arch_standing = false;  // the last check found an arch, which may still break
  std::string transient_text;
  int64_t run_index = -1;
  uint64_t seed = 0;
  bool auto_mode = false;
  Protocol protocol = Protocol::kRefill;
  int avalanche = 0;         // its index in the fill's sequence: > 0 when a perturbation started it
  bool can_perturb = false;  // a held clog of a sequence protocol: P starts the next avalanche
  // What the protocol says it is doing (Simulation::protocol_notes): "unclog: avalanche 2 of at
  // most 10 of this fill", "tap: 1 of 3 taps done", the grains in line of sight.
  std::vector<ProtocolNote> protocol_notes;
  std::string verdict;       // this silo's verdict, once final
  std::string last_verdict;  // the most recent verdict of any silo (Auto keeps showing it)
  // --replay: which journal line is on screen ("square D = 3 run 2"), and once it has ended,
  // "replayed exactly: ..." or what differs and why (replay_exact 1 / 0; -1 while it runs).
  std::string replay_run, replay_text;
  int replay_exact = -1;
};

Status make_status(const Session& session);

}  // namespace clogbox::viewer
