// The steppable silo: phases and the protocol's rules on top of SiloWorld (SPEC.md, "One
// avalanche"). Batches and the viewer both go through this class, so they cannot disagree.
#include "clogbox/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "arch.h"
#include "contact_graph.h"
#include "fill.h"
#include "silo_world.h"
#include "state_hash.h"

namespace clogbox {

namespace {
// Grains are removed this far below the base: far enough that they no longer touch anything above.
constexpr float kRemoveDepth = 3.0f;
}  // namespace

struct Simulation::Impl {
  Config config;
  uint64_t seed;
  std::unique_ptr<SiloWorld> silo;
  std::vector<b2Body*> bodies;  // by grain id; nullptr once removed
  std::vector<char> passed;     // by grain id
  Phase phase = Phase::kEmpty;
  int64_t steps = 0;  // in the current phase (settling or discharge)
  int64_t last_pass_step = 0;
  int64_t window_steps = 0;  // the clog timeout in steps
  int64_t quiet_steps = 0;   // consecutive steps under the quiescence speed
  int passed_count = 0;
  Packing info;  // fill and settle facts
  RunResult result;
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();

  Impl(const Config& c, uint64_t s) : config(c), seed(s) {
    window_steps = int64_t(std::ceil(config.clog_timeout / config.dt() - 1e-9));
  }

  double dt() const { return config.dt(); }
  double now() const { return double(steps) * dt(); }
  double speed_unit() const { return std::sqrt(config.gravity_units()); }  // sqrt(g d) in d/s

  void build(double wall_top) {
    bodies.clear();
    passed.clear();
    passed_count = 0;
    silo = std::make_unique<SiloWorld>(config, wall_top);
  }

  void add_bodies(const std::vector<Packing::Body>& grains) {
    for (size_t i = 0; i < grains.size(); ++i) {
      bodies.push_back(silo->add_grain(int(i), grains[i].x, grains[i].y, grains[i].angle));
      passed.push_back(0);
    }
  }

  // Largest speed of any grain, counting the rim speed of rotation.
  double max_speed() const {
    const double R = silo->geometry().circumradius;
    double m = 0;
    for (size_t i = 0; i < bodies.size(); ++i) {
      if (!bodies[i] || passed[i]) continue;
      const b2Body* b = bodies[i];
      m = std::max(m, double(b->GetLinearVelocity().Length()) +
                          std::abs(double(b->GetAngularVelocity())) * R);
    }
    return m;
  }

  void step_settling() {
    silo->step();
    ++steps;
    const double t = now();
    if (t >= config.settle_min_time && max_speed() < config.settle_speed * speed_unit()) {
      info.settled = true;
      end_settling(Phase::kSettled);
    } else if (t >= config.settle_max_time) {
      info.settled = false;
      end_settling(Phase::kUnsettled);
    }
  }

  void end_settling(Phase next) {
    info.settle_time = now();
    info.settle_steps = steps;
    phase = next;
    if (next == Phase::kUnsettled) finish_result(Outcome::kUnsettled);
  }

  void step_discharging() {
    silo->step();
    ++steps;
    for (size_t i = 0; i < bodies.size(); ++i) {
      b2Body* b = bodies[i];
      if (!b) continue;
      const float y = b->GetPosition().y;
      if (!passed[i] && y < 0.0f) {  // the centre fell below the base: it has passed
        passed[i] = 1;
        ++passed_count;
        last_pass_step = steps;
      }
      if (y < -kRemoveDepth) {
        silo->remove_grain(b);
        bodies[i] = nullptr;
      }
    }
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

  bool all_asleep() const {
    for (size_t i = 0; i < bodies.size(); ++i)
      if (bodies[i] && !passed[i] && bodies[i]->IsAwake()) return false;
    return true;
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
    if (held) {
      result.arch = arch_of(*silo, bodies, passed);
      finish_discharge(Outcome::kClogged);
    } else {
      finish_discharge(Outcome::kDischarged);
    }
  }

  void finish_discharge(Outcome outcome) {
    result.discharge_steps = steps;
    result.flow_time = double(last_pass_step) * dt();
    result.duration = outcome == Outcome::kTimedOut
                          ? now()
                          : double(last_pass_step) * dt() + double(window_steps) * dt();
    result.size = passed_count;
    result.flow_rate = result.flow_time > 0 ? passed_count / result.flow_time : 0;
    finish_result(outcome);
    phase = outcome == Outcome::kClogged      ? Phase::kClogged
            : outcome == Outcome::kDischarged ? Phase::kDischarged
                                              : Phase::kTimedOut;
  }

  void finish_result(Outcome outcome) {
    result.outcome = outcome;
    result.censored = outcome == Outcome::kDischarged || outcome == Outcome::kTimedOut;
    result.seed = seed;
    result.remaining = in_silo();
    result.packing_info = info;
    result.packing_info.bodies.clear();
    result.state_hash = hash();
    result.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (outcome == Outcome::kUnsettled) phase = Phase::kUnsettled;
  }

  int in_silo() const { return int(bodies.size()) - passed_count; }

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

Simulation::Simulation(const Config& config, uint64_t seed)
    : impl_(std::make_unique<Impl>(config, seed)) {
  impl_->build(config.height);
}

Simulation::~Simulation() = default;

void Simulation::fill() {
  Impl& s = *impl_;
  const FillResult f = random_fill(s.config, s.silo->geometry(), s.silo->grain_shape(), s.seed);
  s.build(f.wall_top);
  std::vector<Packing::Body> grains;
  for (const Placement& p : f.grains) grains.push_back({p.x, p.y, p.angle});
  s.add_bodies(grains);
  s.info = Packing{};
  s.info.fill_height = f.fill_height;
  s.info.wall_top = f.wall_top;
  s.steps = 0;
  s.phase = Phase::kSettling;
}

void Simulation::load(const Packing& p) {
  Impl& s = *impl_;
  s.build(std::max(p.wall_top, s.config.height));
  s.add_bodies(p.bodies);
  s.info = p;
  s.info.bodies.clear();
  s.steps = 0;
  s.phase = p.settled ? Phase::kSettled : Phase::kUnsettled;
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
  s.steps = 0;
  s.last_pass_step = 0;
  s.quiet_steps = 0;
  s.started = std::chrono::steady_clock::now();
  s.phase = Phase::kDischarging;
}

void Simulation::step() {
  switch (impl_->phase) {
    case Phase::kSettling:
      impl_->step_settling();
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
  while (n < max_steps &&
         (impl_->phase == Phase::kSettling || impl_->phase == Phase::kDischarging)) {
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
const RunResult& Simulation::result() const { return impl_->result; }
uint64_t Simulation::state_hash() const { return impl_->hash(); }

Packing Simulation::packing() const {
  const Impl& s = *impl_;
  Packing p = s.info;
  p.bodies.clear();
  for (const b2Body* b : s.bodies) {
    if (!b) continue;  // only meaningful before opening, when no grain has been removed
    p.bodies.push_back({b->GetPosition().x, b->GetPosition().y, b->GetAngle()});
  }
  return p;
}

Frame Simulation::frame() const {
  const Impl& s = *impl_;
  Frame f;
  f.geometry = s.silo->geometry();
  f.width = s.config.width;
  f.height = s.config.height;
  f.wall_top = s.silo->wall_top();
  f.aperture = s.config.aperture;
  f.aperture_open = s.silo->aperture_open();
  f.base_offset = s.silo->box()->GetPosition().y;
  f.phase = s.phase;
  f.time = s.now();
  f.passed = s.passed_count;
  f.total_grains = int(s.bodies.size());
  const std::vector<b2Vec2> segs = s.silo->wall_segments();
  for (size_t i = 0; i + 1 < segs.size(); i += 2)
    f.walls.push_back({{segs[i].x, segs[i].y}, {segs[i + 1].x, segs[i + 1].y}});
  const std::vector<int> contacts = contact_counts(*s.silo, int(s.bodies.size()));
  std::vector<char> in_arch(s.bodies.size(), 0);
  for (int id : s.result.arch.grains) in_arch[id] = 1;
  if (s.phase == Phase::kClogged) f.arch = s.result.arch.grains;
  for (size_t i = 0; i < s.bodies.size(); ++i) {
    const b2Body* b = s.bodies[i];
    if (!b) continue;
    GrainState g;
    g.id = int(i);
    g.x = b->GetPosition().x;
    g.y = b->GetPosition().y;
    g.angle = b->GetAngle();
    g.speed = b->GetLinearVelocity().Length();
    g.contacts = contacts[i];
    g.in_arch = s.phase == Phase::kClogged && in_arch[i];
    g.passed = s.passed[i];
    f.grains.push_back(g);
  }
  return f;
}

}  // namespace clogbox
