// The steppable silo: phases and the protocol's rules on top of SiloWorld (docs/physics.md, "One
// avalanche" and "Other protocols"). Batches and the viewer both go through this class, so they
// cannot disagree.
#include "clogbox/simulation.h"

#include "line_of_sight.h"
#include "simulation_impl.h"

namespace clogbox {

Simulation::Simulation(const Config& config, uint64_t seed)
    : impl_(std::make_unique<Impl>(config, seed)) {
  impl_->build(config.height);
}

Simulation::~Simulation() = default;

void Simulation::fill() {
  Impl& s = *impl_;
  const FillResult f = random_fill(s.config, s.silo->grain_shape(), s.seed);
  s.build(f.wall_top);
  s.layered.clear();
  s.layer_start.clear();
  s.next_layer = 0;
  s.settle_start = 0;
  if (!f.layer_start.empty()) {  // the first layer rests on the base; the others come later
    s.layered = f.grains;
    s.layer_start = f.layer_start;
    s.layer_top = f.fill_height;
    s.add_layer(s.next_layer++, 0.0f);
  } else {
    std::vector<Packing::Body> grains;
    for (const Placement& p : f.grains) grains.push_back({p.x, p.y, p.angle});
    s.add_bodies(grains);
  }
  s.info = Packing{};
  s.info.fill_height = f.fill_height;
  s.info.wall_top = f.wall_top;
  s.steps = 0;
  s.rules->reset();
  s.results.clear();
  s.done = false;
  s.phase = Phase::kSettling;
}

void Simulation::load(const Packing& p) {
  Impl& s = *impl_;
  s.build(std::max(p.wall_top, s.config.height));
  s.add_bodies(p.bodies);
  s.info = p;
  s.info.bodies.clear();
  s.steps = 0;
  s.results.clear();
  s.done = false;
  s.result = RunResult{};
  s.phase = Phase::kSettled;
  if (!p.settled) s.finish_result(Outcome::kUnsettled);
}

void Simulation::open_aperture() {
  Impl& s = *impl_;
  if (s.phase == Phase::kSettled) {
    // Always discharge from the stored packing (velocities zero), exactly as a batch that reuses
    // a packing does: the viewer's avalanche for a seed is the batch's avalanche for that seed.
    load(packing());
  } else if (s.phase != Phase::kSettling) {
    return;
  }
  s.silo->open_aperture();
  s.restart_window();
  s.arches.reset();
  s.passed_count = 0;
  s.result = RunResult{};
  s.started = std::chrono::steady_clock::now();
  s.phase = Phase::kDischarging;
}

void Simulation::step() {
  switch (impl_->phase) {
    case Phase::kSettling:
      impl_->step_settling();
      break;
    case Phase::kTapping:
      impl_->step_protocol_phase();
      break;
    case Phase::kDischarging:
      impl_->step_discharging();
      break;
    default:
      break;
  }
}

int64_t Simulation::advance(int64_t max_steps) {
  int64_t n = 0;
  auto moving = [&] {
    const Phase p = impl_->phase;
    return p == Phase::kSettling || p == Phase::kTapping || p == Phase::kDischarging;
  };
  while (n < max_steps && moving()) {
    step();
    ++n;
  }
  return n;
}

Phase Simulation::phase() const { return impl_->phase; }
const Config& Simulation::config() const { return impl_->config; }
uint64_t Simulation::seed() const { return impl_->seed; }
double Simulation::time() const { return impl_->now(); }
double Simulation::time_since_last_pass() const {
  return double(impl_->steps - impl_->last_pass_step) * impl_->dt();
}
int Simulation::passed() const { return impl_->passed_count; }
int Simulation::in_silo() const { return impl_->in_silo(); }
int64_t Simulation::step_count() const { return impl_->steps; }
int Simulation::transient_arches() const { return impl_->arches.broken(); }
std::vector<int> Simulation::live_arch() const {
  return impl_->phase == Phase::kDischarging ? impl_->arches.arch() : std::vector<int>{};
}
const RunResult& Simulation::result() const { return impl_->result; }
uint64_t Simulation::state_hash() const { return impl_->hash(); }
const std::vector<RunResult>& Simulation::results() const { return impl_->results; }
bool Simulation::sequence_done() const { return impl_->done; }
int Simulation::taps_done() const { return impl_->rules->cycles_done(); }
void Simulation::perturb() { impl_->perturb(); }

std::vector<ProtocolNote> Simulation::protocol_notes() const {
  const Impl& s = *impl_;
  const bool clog_held = s.phase == Phase::kClogged && s.rules->shows_line_of_sight() && !s.done;
  const int sight = clog_held ? static_cast<int>(line_of_sight().size()) : 0;
  const bool at_rest = s.phase != Phase::kEmpty && s.phase != Phase::kSettling;
  const Packing& facts = phase_is_final(s.phase) ? s.result.packing_info : s.info;
  const ProtocolView view{s.config, s.phase, s.result, s.done, sight, at_rest ? &facts : nullptr};
  return s.rules->notes(view);
}

std::vector<int> Simulation::line_of_sight() const {
  Impl& s = *impl_;
  return line_of_sight_grains(*s.silo, s.bodies, s.passed);
}

}  // namespace clogbox
