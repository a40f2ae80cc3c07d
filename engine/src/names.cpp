// Printable names of phases and outcomes (journals, JSON, the viewer's status line).
#include "clogbox/frame.h"
#include "clogbox/simulation.h"

namespace clogbox {

const char* phase_name(Phase phase) {
  switch (phase) {
    case Phase::kEmpty:
      return "empty";
    case Phase::kSettling:
      return "settling";
    case Phase::kSettled:
      return "settled";
    case Phase::kUnsettled:
      return "unsettled";
    case Phase::kTapping:
      return "tapping";
    case Phase::kDischarging:
      return "discharging";
    case Phase::kClogged:
      return "clogged";
    case Phase::kDischarged:
      return "discharged";
    case Phase::kTimedOut:
      return "timed out";
  }
  return "unknown";
}

bool phase_is_final(Phase phase) {
  return phase == Phase::kUnsettled || phase == Phase::kClogged || phase == Phase::kDischarged ||
         phase == Phase::kTimedOut;
}

const char* outcome_name(Outcome outcome) {
  switch (outcome) {
    case Outcome::kClogged:
      return "clogged";
    case Outcome::kDischarged:
      return "discharged";
    case Outcome::kUnsettled:
      return "unsettled";
    case Outcome::kTimedOut:
      return "timeout";
  }
  return "unknown";
}

}  // namespace clogbox
