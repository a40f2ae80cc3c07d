#include "status.h"

#include <sstream>

#include "clogbox/number_format.h"
#include "session.h"

namespace clogbox::viewer {

// The engine's phase name, with what someone watching the silo wants to know next.
std::string phase_label(Phase phase, double since_last_pass, double clog_timeout) {
  switch (phase) {
    case Phase::kEmpty:
      return "filling";
    case Phase::kSettled:
      return "settled: ready to open";
    case Phase::kUnsettled:
      return "unsettled (settling hit its time cap)";
    case Phase::kDischarging:
      if (since_last_pass >= kWaitingFraction * clog_timeout) return "waiting for the clog rule";
      break;
    default:
      break;
  }
  return phase_name(phase);
}

std::string tapping_label(Phase phase, int taps_done, int taps) {
  // A stream, not operator+ on strings: GCC 12 warns falsely (-Wrestrict, GCC bug 105651) there.
  std::ostringstream out;
  if (phase == Phase::kTapping)
    out << "tapping (" << taps_done + 1;
  else
    out << "settling (after tap " << taps_done;
  out << '/' << taps << ')';
  return out.str();
}

namespace {
std::string grains(int n) { return std::to_string(n) + (n == 1 ? " grain" : " grains"); }
}  // namespace

std::string verdict_line(const RunResult& r) {
  switch (r.outcome) {
    case Outcome::kClogged:
      return "clogged after " + grains(r.s) + ", arch of " +
             grains(static_cast<int>(r.arch.grains.size()));
    case Outcome::kDischarged:
      return "discharged: nothing held over the aperture, at least " + grains(r.s) +
             " passed (censored)";
    case Outcome::kTimedOut:
      return "timed out after " + grains(r.s) + " (censored)";
    case Outcome::kUnsettled:
      return "unsettled: the packing never came to rest";
  }
  return "";
}

std::string transient_line(int k, bool standing) {
  std::string text = "transient arches: " + std::to_string(k) + " formed and broke";
  return standing ? text + " (one standing now)" : text;
}

Status make_status(const Session& session) {
  Status s;
  s.auto_mode = session.auto_mode();
  s.run_index = session.run_index();
  s.seed = session.run_seed();
  s.clog_timeout = session.running_config().clog_timeout;
  if (session.last_result()) s.last_verdict = verdict_line(*session.last_result());
  if (const auto& replay = session.replay()) {
    const JournalRecord& r = replay->record;
    s.replay_run = shape_name(r.shape) + " D = " + format_double(r.aperture) + " run " +
                   std::to_string(r.run) +
                   (r.avalanche ? " avalanche " + std::to_string(r.avalanche) : "");
    if (const auto verdict = session.replay_verdict()) {
      s.replay_text = verdict->line;
      s.replay_exact = verdict->exact ? 1 : 0;
    }
  }
  const Simulation* sim = session.simulation();
  if (!sim) {
    s.phase_text = "no silo: press New fill";
    return s;
  }
  s.has_silo = true;
  s.phase = sim->phase();
  s.time = sim->time();
  s.passed = sim->passed();
  s.in_silo = sim->in_silo();
  s.total = sim->config().grains;
  s.step_count = sim->step_count();
  s.transient_arches = sim->transient_arches();
  const bool opened = s.phase == Phase::kDischarging || s.phase == Phase::kClogged ||
                      s.phase == Phase::kDischarged || s.phase == Phase::kTimedOut;
  s.since_last_pass = opened ? sim->time_since_last_pass() : 0;
  s.phase_text = phase_label(s.phase, s.since_last_pass, s.clog_timeout);
  const Config& c = sim->config();
  s.protocol = c.protocol;
  s.avalanche = sim->result().avalanche;
  s.can_perturb = session.can_perturb();
  // Whatever the protocol, its own words (engine/src/protocol_*.cpp): nothing here knows which.
  s.protocol_notes = sim->protocol_notes();
  const int taps_done = sim->taps_done();
  if (s.phase == Phase::kTapping || (s.phase == Phase::kSettling && taps_done > 0))
    s.phase_text = tapping_label(s.phase, taps_done, c.taps);
  if (opened && s.time > 0) s.flow_rate = s.passed / s.time;
  if (s.phase == Phase::kDischarging) {
    s.recent_flow_rate = session.recent_flow_rate();
    s.arch_standing = !sim->live_arch().empty();
  }
  s.transient_text = transient_line(s.transient_arches, s.arch_standing);
  if (const RunResult* r = session.finished()) {
    s.verdict = verdict_line(*r);
    if (r->outcome != Outcome::kUnsettled && r->flow_time_s > 0) s.flow_rate = r->flow_rate;
  }
  return s;
}

}  // namespace clogbox::viewer
