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
#include "clogbox/run_result.h"

namespace clogbox {

// The seed of run `run_index` of a batch: depends on the base seed, the shape and the run index,
// never on the aperture, so one packing can be discharged through every aperture of a sweep.
uint64_t derive_run_seed(uint64_t base_seed, Shape shape, int64_t run_index);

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

// One line a front end shows about what the avalanche protocol is doing ("unclog: avalanche 2 of
// at most 10 of this fill", "tap: 1 of 3 taps done"). Written by the protocol itself
// (engine/src/protocol_*.cpp), so a front end shows any protocol's state without knowing it.
struct ProtocolNote {
  std::string text;
  // About the grains the next perturbation removes (the frame's line_of_sight flags): a front end
  // draws it in their colour and may add how to perturb.
  bool line_of_sight = false;
};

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
  std::vector<ProtocolNote> protocol_notes() const;  // what the protocol is doing, now
  uint64_t state_hash() const;                       // FNV-1a over every grain's transform bits

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace clogbox
