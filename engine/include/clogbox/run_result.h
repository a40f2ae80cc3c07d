// What one avalanche records: the settled packing it started from, the arch that stopped it, its
// outcome and its measures. Plain data, no Box2D and no configuration, so the arch finder, the
// journal and the front ends can use it without the simulation. Members carry the journal's
// column names (docs/cli.md) where the journal has the quantity.
#pragma once

#include <cstdint>
#include <vector>

namespace clogbox {

// A settled packing: the state of every grain when settling ended, with the aperture closed.
// Independent of the aperture. Discharges are always built from one of these (whether just settled
// or reused), so a reused packing gives exactly the avalanche of a freshly settled one.
struct Packing {
  struct Body {
    float x, y, angle;  // Box2D's own floats, stored bit for bit
  };
  std::vector<Body> bodies;
  bool settled = false;      // false when settling hit settle_max_time
  double fill_height = 0;    // top of the highest grain placed by the fill, in d
  double wall_top = 0;       // side walls' top (>= height when the fill had to go above it)
  double settle_time_s = 0;  // simulated seconds of settling
  int64_t settle_steps = 0;
  double packing_fraction_before_tap = 0;  // tap protocol only (0 otherwise)
  double packing_fraction = 0;             // of the packing as stored
  double packing_order = 0;  // bond-orientational order |<exp(6 i phi)>| of its contacts (bulk)
};

// The blocking arch found after a clog (README, physics: "The arch").
struct Arch {
  std::vector<int> path;    // shortest left-base -> right-base path of grain ids, before trimming
  std::vector<int> grains;  // the arch proper, left to right
  double span = 0;          // horizontal extent of the arch grains' centres, in d
  double height = 0;        // height of the arch grains' centre of mass above the base, in d
};

enum class Outcome { kClogged, kDischarged, kUnsettled, kTimedOut };
const char* outcome_name(Outcome outcome);

// Everything recorded about one avalanche.
struct RunResult {
  Outcome outcome = Outcome::kUnsettled;
  uint64_t seed = 0;
  int s = 0;                         // grains that passed (a lower bound when censored)
  bool censored = false;             // discharged or timed out: the true s is at least s
  int remaining = 0;                 // grains left in the silo at the end
  Arch arch;                         // empty unless clogged
  double duration_s = 0;             // simulated seconds from opening to the end of the clog window
  double flow_time_s = 0;            // simulated seconds from opening to the last grain passing
  double flow_rate = 0;              // grains per second over the avalanche (s / flow_time_s)
  bool window_ended_asleep = false;  // the clog window closed early, every body asleep
  bool window_ended_quiescent = false;  // ... by the optional quiescence shortcut
  double arch_side_share = 0;           // clogs: share of the arch's contacts that are side to side
  // When the window closed: grains still awake, their mean height above the base and mean
  // distance from the aperture's centre (d). What kept a pile from sleeping, and where.
  int awake_grains = 0;
  double awake_height = 0;
  double awake_distance = 0;
  int64_t discharge_steps = 0;
  // Arches that formed and broke before the clog was declared, found every kArchCheckSteps steps
  // (docs/physics.md, "Transient arches"); the arch that held is not among them.
  int transient_arches = 0;
  Packing packing_info;     // fill/settle facts (bodies not kept)
  uint64_t state_hash = 0;  // FNV-1a of the final grain transforms and the end step
  // unclog protocol
  int avalanche = 0;  // position in the sequence of avalanches of one fill
  bool first_of_fill = true;
  bool sequence_end = true;  // the last avalanche of its fill (always, but for unclog)
  int perturbation_tries = 0;
  double wall_s = 0;  // real time spent, informative only (never hashed)
  // CPU seconds of the thread that ran it (a batch's runs only; 0 elsewhere): far less inflated
  // than wall_s when the machine is shared, so the cost a plan should use. Never hashed.
  double cpu_s = 0;
};

}  // namespace clogbox
