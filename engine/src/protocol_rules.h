// What a protocol decides while a Simulation runs: the hooks Simulation calls at the points where
// refill, unclog and tap differ, and the part of the silo they may touch. One implementation per
// file (protocol_refill.cpp, protocol_unclog.cpp, protocol_tap.cpp); the list of protocols and
// their traits is clogbox/protocol.h. A new protocol is its enum value, its entry in
// protocol_list.cpp, its rules file, its case in make_protocol_rules and, if it has parameters,
// their Config fields: at most five files, none of them in a front end.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "clogbox/simulation.h"
#include "silo_world.h"

namespace clogbox {

// The running silo as a protocol sees it: references into the Simulation's own state.
struct SiloState {
  const Config& config;
  SiloWorld& silo;
  std::vector<b2Body*>& bodies;  // by grain id; nullptr once removed
  std::vector<char>& passed;     // by grain id: centre below the base
  int& below;                    // grains flagged in `passed` right now
  Packing& info;                 // the packing's facts (fill, settle, taps)
  RunResult& result;             // the avalanche under way
  void wake_all() const {
    for (b2Body* b : bodies)
      if (b) b->SetAwake(true);
  }
};

// What a protocol's notes read: plain values of the running silo.
struct ProtocolView {
  const Config& config;
  Phase phase;
  const RunResult& result;  // the avalanche under way (its index in the fill's sequence)
  bool sequence_done;       // the fill has no further avalanche
  int line_of_sight;        // grains perturb() would remove now (after a clog; else 0)
  // The packing's facts once the pile has come to rest (the stored packing's during and after
  // the discharge); nullptr while filling and settling.
  const Packing* packing;
};

class ProtocolRules {
 public:
  virtual ~ProtocolRules() = default;
  // A new fill: forget what the protocol did to the previous one.
  virtual void reset() {}

  // The pile came to rest. True when the protocol takes the silo over (a tap begins) instead of
  // calling it settled; the Simulation then calls step_own_phase until it returns true, and the
  // pile settles again. `packing_fraction` measures the pile as it is.
  virtual bool take_over_at_rest(SiloState&, double /*packing_fraction*/) { return false; }
  virtual bool step_own_phase(SiloState&) { return true; }
  virtual int cycles_done() const { return 0; }  // taps completed (tap protocol)

  // A grain fell out of reach below the base: removed for good, or brought back.
  virtual void grain_out(SiloState& s, int id) {
    s.silo.remove_grain(s.bodies[id]);
    s.bodies[id] = nullptr;
  }
  // True when the avalanche is over without a clog because every grain of the silo has passed
  // (only a protocol that brings grains back can get there with grains still in the silo).
  virtual bool exhausted(const SiloState&, int /*passed_count*/) const { return false; }
  // Whether a discharged avalanche's duration includes the whole clog window (the silo emptied
  // and the window ran out) or ends when it was called (exhausted).
  virtual bool discharge_waits_window() const { return true; }

  // Grains are held over the aperture and nothing has passed since the avalanche began: true
  // when the protocol perturbs again instead of counting a clog of size 0.
  virtual bool retry_empty_clog(SiloState&) { return false; }
  // After an avalanche ended with `outcome`: true when the fill has no further avalanche.
  virtual bool sequence_done(const SiloState&, Outcome /*outcome*/, size_t /*avalanches*/) const {
    return true;
  }
  // Starts the next avalanche of the fill from the held clog (sequence protocols only).
  virtual void perturb(SiloState&) {}
  // Whether a held clog shows the grains the next perturbation would move (the frame's
  // line-of-sight flags), while the fill still has an avalanche to come.
  virtual bool shows_line_of_sight() const { return false; }

  // What the protocol is doing, in words, for a front end's status (Simulation::protocol_notes).
  virtual std::vector<ProtocolNote> notes(const ProtocolView&) const { return {}; }
};

// Grains leave the silo this far below the base (reinjected ones too): far enough that they no
// longer touch anything above it.
inline constexpr float kRemoveDepth = 3.0f;

std::unique_ptr<ProtocolRules> make_refill_rules();
std::unique_ptr<ProtocolRules> make_unclog_rules(uint64_t seed);
std::unique_ptr<ProtocolRules> make_tap_rules(const Config& config);
std::unique_ptr<ProtocolRules> make_protocol_rules(const Config& config, uint64_t seed);

}  // namespace clogbox
