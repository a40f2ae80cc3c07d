#include "status.h"

#include <sstream>

#include "session.h"

namespace clogbox::viewer {

std::string phase_label(Phase phase, double since_last_pass, double clog_timeout) {
  switch (phase) {
    case Phase::kEmpty:
      return "filling";
    case Phase::kSettling:
      return "settling";
    case Phase::kSettled:
      return "settled: ready to open";
    case Phase::kUnsettled:
      return "unsettled (settling hit its time cap)";
    case Phase::kTapping:
      return "tapping";
    case Phase::kDischarging:
      return since_last_pass >= kWaitingFraction * clog_timeout ? "waiting for the clog rule"
                                                                : "discharging";
    case Phase::kClogged:
      return "clogged";
    case Phase::kDischarged:
      return "discharged";
    case Phase::kTimedOut:
      return "timed out";
  }
  return "unknown";
}

namespace {
std::string grains(int n) { return std::to_string(n) + (n == 1 ? " grain" : " grains"); }
}  // namespace

std::string verdict_line(const RunResult& r) {
  switch (r.outcome) {
    case Outcome::kClogged:
      return "clogged after " + grains(r.size) + ", arch of " +
             grains(static_cast<int>(r.arch.grains.size()));
    case Outcome::kDischarged:
      return "discharged: nothing held over the aperture, at least " + grains(r.size) +
             " passed (censored)";
    case Outcome::kTimedOut:
      return "timed out after " + grains(r.size) + " (censored)";
    case Outcome::kUnsettled:
      return "unsettled: the packing never came to rest";
  }
  return "";
}

Status make_status(const Session& session) {
  Status s;
  s.auto_mode = session.auto_mode();
  s.run_index = session.run_index();
  s.seed = session.run_seed();
  s.clog_timeout = session.running_config().clog_timeout;
  if (session.last_result()) s.last_verdict = verdict_line(*session.last_result());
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
  const bool opened = s.phase == Phase::kDischarging || s.phase == Phase::kClogged ||
                      s.phase == Phase::kDischarged || s.phase == Phase::kTimedOut;
  s.since_last_pass = opened ? sim->time_since_last_pass() : 0;
  s.phase_text = phase_label(s.phase, s.since_last_pass, s.clog_timeout);
  if (opened && s.time > 0) s.flow_rate = s.passed / s.time;
  if (s.phase == Phase::kDischarging) s.recent_flow_rate = session.recent_flow_rate();
  if (const RunResult* r = session.finished()) {
    s.verdict = verdict_line(*r);
    if (r->outcome != Outcome::kUnsettled && r->flow_time > 0) s.flow_rate = r->flow_rate;
  }
  return s;
}

}  // namespace clogbox::viewer
