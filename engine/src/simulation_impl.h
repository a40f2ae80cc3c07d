// The state of one steppable silo (Simulation::Impl) and the steps of its phases, shared by
// simulation.cpp (the public API) and simulation_frame.cpp (what front ends draw). Where the
// protocols differ, it asks its ProtocolRules (protocol_rules.h).
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>

#include "arch.h"
#include "arch_watch.h"
#include "clogbox/protocol.h"
#include "clogbox/simulation.h"
#include "contact_graph.h"
#include "diagnostics.h"
#include "fill.h"
#include "pile_measures.h"
#include "protocol_rules.h"
#include "silo_world.h"
#include "state_hash.h"

namespace clogbox {

struct Simulation::Impl {
  Config config;
  uint64_t seed;
  std::unique_ptr<SiloWorld> silo;
  std::vector<b2Body*> bodies;  // by grain id; nullptr once removed
  std::vector<char> passed;     // by grain id: centre below the base (until removed/reinjected)
  int below = 0;                // grains flagged in `passed` right now
  Phase phase = Phase::kEmpty;
  int64_t steps = 0;  // since the start of the current phase
  int64_t last_pass_step = 0;
  int64_t window_steps = 0;  // the clog timeout in steps
  int64_t quiet_steps = 0;   // consecutive steps under the quiescence speed
  int passed_count = 0;      // grains passed in the current avalanche
  Packing info;              // fill, settle and tap facts
  RunResult result;          // the current (or last) avalanche
  std::vector<RunResult> results;
  bool done = false;                     // no further avalanche for this fill
  std::unique_ptr<ProtocolRules> rules;  // where the protocols differ (protocol_rules.h)
  ArchWatch arches;                      // the arch every kArchCheckSteps of a discharge
  // FillMode::kLayers: grains not yet dropped, layer by layer (fill order = grain id).
  std::vector<Placement> layered;
  std::vector<int> layer_start;
  size_t next_layer = 0;
  double layer_top = 0;     // highest grain top within a layer's band, in d
  double settle_start = 0;  // s: settling's clocks (min and max time) run from the last drop
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();

  Impl(const Config& c, uint64_t s) : config(c), seed(s), rules(make_protocol_rules(c, s)) {
    window_steps = int64_t(std::ceil(config.clog_timeout / config.dt() - 1e-9));
  }

  SiloState state() { return {config, *silo, bodies, passed, below, info, result}; }
  double dt() const { return config.dt(); }
  double now() const { return double(steps) * dt(); }
  double speed_unit() const { return std::sqrt(config.gravity_units()); }  // sqrt(g d) in d/s

  void build(double wall_top) {
    bodies.clear();
    passed.clear();
    below = passed_count = 0;
    silo = std::make_unique<SiloWorld>(config, wall_top);
  }

  void add_bodies(const std::vector<Packing::Body>& grains) {
    for (size_t i = 0; i < grains.size(); ++i) {
      bodies.push_back(silo->add_grain(int(i), grains[i].x, grains[i].y, grains[i].angle));
      passed.push_back(0);
    }
  }

  Pile pile() const { return {*silo, bodies, passed}; }
  double max_speed() const { return max_grain_speed(pile()); }
  double packing_fraction() const { return pile_packing_fraction(pile(), config.width); }
  double packing_order() const { return pile_packing_order(pile(), config.width); }
  bool all_asleep() const { return clogbox::all_asleep(pile()); }

  bool at_rest() const {
    switch (config.settle_rule) {
      case SettleRule::kEnergy:
        return energy_speed(pile()) < config.settle_speed * speed_unit();
      case SettleRule::kAsleep:
        return all_asleep();
      case SettleRule::kSpeed:
        break;
    }
    return max_speed() < config.settle_speed * speed_unit();
  }

  // --- layered fill ---

  void add_layer(size_t k, float lift) {
    const int end = k + 1 < layer_start.size() ? layer_start[k + 1] : int(layered.size());
    for (int i = layer_start[k]; i < end; ++i) {
      const Placement& p = layered[i];
      bodies.push_back(silo->add_grain(i, p.x, p.y + lift, p.angle));
      passed.push_back(0);
    }
  }

  // Drops the next layer 1 d above the highest grain once the last has had its time to land.
  void maybe_drop_layer() {
    if (next_layer >= layer_start.size()) return;
    const double t = now();
    if (t - settle_start < kLayerInterval * config.tau()) return;
    float top = 0;
    for (const b2Body* b : bodies) top = std::max(top, b->GetPosition().y);
    const float lift = top + float(silo->geometry().circumradius) + 1.0f;
    add_layer(next_layer++, lift);
    info.fill_height = std::max(info.fill_height, lift + layer_top);
    settle_start = t;
  }

  // --- settling and tapping ---

  void step_settling() {
    maybe_drop_layer();
    silo->step();
    ++steps;
    const double t = now(), since = t - settle_start;
    if (next_layer < layer_start.size()) return;  // grains still to drop
    if (since >= config.settle_min_time && at_rest()) {
      info.settle_time_s += t;
      info.settle_steps += steps;
      SiloState st = state();
      if (rules->take_over_at_rest(st, packing_fraction())) {
        phase = Phase::kTapping;
        return;
      }
      info.settled = true;
      info.packing_fraction = packing_fraction();
      info.packing_order = packing_order();
      phase = Phase::kSettled;
    } else if (since >= config.settle_max_time) {
      info.settle_time_s += t;
      info.settle_steps += steps;
      info.settled = false;
      finish_result(Outcome::kUnsettled);
    }
  }

  void step_protocol_phase() {
    SiloState st = state();
    if (!rules->step_own_phase(st)) return;
    steps = 0;  // the pile settles again, its clocks from zero
    settle_start = 0;
    phase = Phase::kSettling;
  }

  // --- discharge ---

  void step_discharging() {
    silo->step();
    ++steps;
    for (size_t i = 0; i < bodies.size(); ++i) {
      b2Body* b = bodies[i];
      if (!b) continue;
      const float y = b->GetPosition().y;
      if (!passed[i] && y < 0.0f) {  // the centre fell below the base: it has passed
        passed[i] = 1;
        ++below;
        ++passed_count;
        last_pass_step = steps;
      }
      if (y < -kRemoveDepth) {
        SiloState st = state();
        rules->grain_out(st, int(i));
      }
    }
    // Watched before the clog rule decides, so an arch that broke at this very check counts.
    if (steps % kArchCheckSteps == 0) arches.check(*silo, bodies, passed);
    // With reinjection a wide aperture never clogs: past N grains the avalanche is censored, as the
    // refill protocol's discharges are.
    if (rules->exhausted(state(), passed_count)) return finish_discharge(Outcome::kDischarged);
    const int64_t quiet = steps - last_pass_step;
    if (quiet >= window_steps) return decide();
    // Exact early end: every grain in the silo asleep, so nothing can ever move or pass again.
    if (all_asleep()) {
      result.window_ended_asleep = true;
      return decide();
    }
    if (config.quiescence_shortcut) {  // approximate, off by default (Config)
      quiet_steps = max_speed() < config.quiescence_speed * speed_unit() ? quiet_steps + 1 : 0;
      if (double(quiet_steps) * dt() >= config.quiescence_time) {
        result.window_ended_quiescent = true;
        return decide();
      }
    }
    if (now() >= config.max_discharge_time) finish_discharge(Outcome::kTimedOut);
  }

  // The clog rule has fired: an arch holds grains over the aperture, or the silo discharged.
  void decide() {
    const double xc = config.width / 2, half = config.aperture / 2;
    bool held = false;
    for (size_t i = 0; i < bodies.size() && !held; ++i) {
      if (!bodies[i] || passed[i]) continue;
      const b2Vec2 p = bodies[i]->GetPosition();
      held = p.y > 0.0f && std::abs(p.x - xc) < half;
    }
    if (!held) return finish_discharge(Outcome::kDischarged);
    // Unclog: a perturbation that restarted nothing is repeated, not counted as an avalanche.
    SiloState st = state();
    if (passed_count == 0 && rules->retry_empty_clog(st)) return restart_window();
    result.arch = arch_of(*silo, bodies, passed);
    result.arch_side_share = arch_side_share(*silo, result.arch.grains);
    finish_discharge(Outcome::kClogged);
  }

  void finish_discharge(Outcome outcome) {
    const AwakeSummary awake = awake_summary(*silo, bodies, passed);
    result.awake_grains = awake.grains;
    result.awake_height = awake.height;
    result.awake_distance = awake.distance;
    result.discharge_steps = steps;
    result.transient_arches = arches.broken();
    result.flow_time_s = double(last_pass_step) * dt();
    const bool window_ran = outcome == Outcome::kClogged ||
                            (outcome == Outcome::kDischarged && rules->discharge_waits_window());
    result.duration_s = window_ran ? double(last_pass_step + window_steps) * dt() : now();
    result.s = passed_count;
    result.flow_rate = result.flow_time_s > 0 ? passed_count / result.flow_time_s : 0;
    finish_result(outcome);
  }

  void finish_result(Outcome outcome) {
    result.outcome = outcome;
    result.censored = outcome == Outcome::kDischarged || outcome == Outcome::kTimedOut;
    result.seed = seed;
    result.remaining = in_silo();
    result.packing_info = info;
    result.packing_info.bodies.clear();
    result.state_hash = hash();
    result.wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    phase = outcome == Outcome::kClogged      ? Phase::kClogged
            : outcome == Outcome::kDischarged ? Phase::kDischarged
            : outcome == Outcome::kTimedOut   ? Phase::kTimedOut
                                              : Phase::kUnsettled;
    if (outcome != Outcome::kUnsettled) results.push_back(result);
    done = rules->sequence_done(state(), outcome, results.size());
  }

  // --- the next avalanche of a fill (sequence protocols) ---

  void restart_window() { steps = last_pass_step = quiet_steps = 0; }

  void perturb() {
    if (!protocol_info(config.protocol).avalanche_sequence || phase != Phase::kClogged || done)
      return;
    const int index = result.avalanche + 1;
    result = RunResult{};
    result.avalanche = index;
    result.first_of_fill = false;
    result.perturbation_tries = 1;
    SiloState st = state();
    rules->perturb(st);
    arches.reset();
    restart_window();
    passed_count = 0;
    started = std::chrono::steady_clock::now();
    phase = Phase::kDischarging;
  }

  int in_silo() const { return int(bodies.size()) - below; }

  uint64_t hash() const {
    Fnv1a h;
    for (size_t i = 0; i < bodies.size(); ++i) {
      if (!bodies[i] || passed[i]) continue;
      const b2Transform& xf = bodies[i]->GetTransform();
      h.add(int32_t(i));
      h.add(xf.p.x);
      h.add(xf.p.y);
      h.add(xf.q.s);
      h.add(xf.q.c);
    }
    h.add(steps);
    h.add(int32_t(passed_count));
    return h.value();
  }
};

}  // namespace clogbox
