// One silo: fill, settle, open, discharge, clog, arch. Steppable one step at a time (the viewer) or
// run to the end in one call (batches). Everything is deterministic for a given configuration and
// seed, bit for bit, on one binary.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "clogbox/config.h"
#include "clogbox/frame.h"

namespace clogbox {

// The seed of run `run_index` of a batch: depends on the base seed, the shape and the run index,
// never on the aperture, so one packing can be discharged through every aperture of a sweep.
uint64_t derive_run_seed(uint64_t base_seed, Shape shape, int64_t run_index);

// A settled packing: the state of every grain when settling ended, with the aperture closed.
// Independent of the aperture. Discharges are always built from one of these (whether just settled
// or reused), so a reused packing gives exactly the avalanche of a freshly settled one.
struct Packing {
  struct Body {
    float x, y, angle;  // Box2D's own floats, stored bit for bit
  };
  std::vector<Body> bodies;
  bool settled = false;    // false when settling hit settle_max_time
  double fill_height = 0;  // top of the highest grain placed by the fill, in d
  double wall_top = 0;     // side walls' top (>= height when the fill had to go above it)
  double settle_time = 0;  // simulated seconds of settling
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
  double com_height = 0;    // height of the arch grains' centre of mass above the base, in d
};

enum class Outcome { kClogged, kDischarged, kUnsettled, kTimedOut };
const char* outcome_name(Outcome outcome);

// Everything recorded about one avalanche.
struct RunResult {
  Outcome outcome = Outcome::kUnsettled;
  uint64_t seed = 0;
  int size = 0;                      // s: grains that passed (a lower bound when censored)
  bool censored = false;             // discharged or timed out: s >= size
  int remaining = 0;                 // grains left in the silo at the end
  Arch arch;                         // empty unless clogged
  double duration = 0;               // simulated seconds from opening to the end of the clog window
  double flow_time = 0;              // simulated seconds from opening to the last grain passing
  double flow_rate = 0;              // grains per second over the avalanche (size / flow_time)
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
  int avalanche_index = 0;  // position in the sequence of avalanches of one fill
  bool first_of_fill = true;
  bool last_of_sequence = true;  // the last avalanche of its fill (always, but for unclog)
  int perturbation_tries = 0;
  double wall_seconds = 0;  // real time spent, informative only (never hashed)
};

class Simulation;

// Sees a discharge as it runs, for writers of its states (clogbox/state_dump.h). It only reads
// the Simulation it is shown, so a discharge observed gives the same avalanche, bit for bit, as
// one that is not. started(): the aperture has just opened (and, under the unclog protocol, a
// perturbation has started the next avalanche); stepped(): one time step has been taken;
// finished(): the fill's last avalanche has ended (not called for a packing that never settled).
class DischargeObserver {
 public:
  virtual ~DischargeObserver() = default;
  virtual void started(const Simulation& /*sim*/) {}
  virtual void stepped(const Simulation& /*sim*/) {}
  virtual void finished(const Simulation& /*sim*/) {}
};

// Fill a new silo from `seed` and settle it with the aperture closed (and tap it for the tap
// protocol). Independent of config.aperture.
Packing settle_packing(const Config& config, uint64_t seed);

// Discharge a settled packing through config.aperture until the clog rule decides; shown to
// `observer` (if not null) at the opening, after every step and at the end.
RunResult discharge_packing(const Config& config, const Packing& packing, uint64_t seed,
                            DischargeObserver* observer = nullptr);

// settle_packing + discharge_packing: one avalanche of the refill protocol.
RunResult run_avalanche(const Config& config, uint64_t seed);

// Every avalanche of one fill under config.protocol: one for refill and tap; for unclog, up to
// config.avalanches, each started by perturbing the previous clog (the first is flagged
// first_of_fill). An unclog sequence ends early when an avalanche exceeds N grains (censored).
// `observer` (if not null) sees every avalanche of the sequence, then the end.
std::vector<RunResult> discharge_sequence(const Config& config, const Packing& packing,
                                          uint64_t seed, DischargeObserver* observer = nullptr);

// Packing fraction of a pile from its grain centres, in a region 2 d clear of the walls and the
// base and 3 d below the free surface (centre counting). 0 when the pile is too small for it.
double measure_packing_fraction(const std::vector<Vec2>& centres, const GrainGeometry& geometry,
                                double width, double base_y = 0);

// A steppable silo for interactive front ends and tests. Phases advance on their own:
// kEmpty -fill()-> kSettling -> kSettled (or kUnsettled) -open_aperture()-> kDischarging ->
// kClogged / kDischarged / kTimedOut.
class Simulation {
 public:
  Simulation(const Config& config, uint64_t seed);  // config must validate
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  void fill();                  // place the grains at random (kEmpty -> kSettling)
  void load(const Packing& p);  // place a stored packing (-> kSettled)
  void open_aperture();         // kSettled or kSettling -> kDischarging (t = 0)
  void step();                  // one time step; no-op in a final phase
  // Steps until the phase is final or `max_steps` steps were taken; returns the steps taken.
  int64_t advance(int64_t max_steps);

  Phase phase() const;
  const Config& config() const;
  uint64_t seed() const;
  double time() const;  // s since opening (or since fill before opening)
  double time_since_last_pass() const;
  int passed() const;
  int in_silo() const;                 // grains whose centre has not passed (N - passed)
  int64_t step_count() const;          // steps since the start of this phase
  int transient_arches() const;        // arches formed and broken in this avalanche so far
  std::vector<int> live_arch() const;  // while discharging: the arch of the last check, if any
  Frame frame() const;                 // everything a renderer needs, now
  Packing packing() const;             // the current state as a packing
  const RunResult& result() const;     // filled in when the phase becomes final

  // Unclog protocol. After a clog, perturb() removes the grains with a free line of sight to the
  // aperture's centre, reinjects them at the top and starts the next avalanche (repeating the
  // perturbation when the flow does not restart within the clog timeout).
  std::vector<int> line_of_sight() const;  // the grains perturb() would remove now
  void perturb();
  bool sequence_done() const;                     // no further avalanche for this fill
  const std::vector<RunResult>& results() const;  // every avalanche finished so far
  int taps_done() const;
  uint64_t state_hash() const;  // FNV-1a over every grain's transform bits

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace clogbox
