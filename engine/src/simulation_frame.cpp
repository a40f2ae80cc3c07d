// What front ends draw of a Simulation: its Frame (grains, walls, the arch, the line of sight)
// and the packing it holds.
#include "line_of_sight.h"
#include "simulation_impl.h"

namespace clogbox {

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
  f.taps_done = s.rules->cycles_done();
  f.avalanche = s.result.avalanche;
  f.phase = s.phase;
  f.time = s.now();
  f.passed = s.passed_count;
  f.total_grains = int(s.bodies.size());
  f.live_arch = live_arch();
  f.transient_arches = s.arches.broken();
  const std::vector<b2Vec2> segs = s.silo->wall_segments();
  for (size_t i = 0; i + 1 < segs.size(); i += 2)
    f.walls.push_back({{segs[i].x, segs[i].y}, {segs[i + 1].x, segs[i + 1].y}});
  const std::vector<int> contacts = contact_counts(*s.silo, int(s.bodies.size()));
  const bool clogged = s.phase == Phase::kClogged;
  std::vector<char> in_arch(s.bodies.size(), 0), sight(s.bodies.size(), 0);
  if (clogged) {
    for (int id : s.result.arch.grains) in_arch[id] = 1;
    f.arch = s.result.arch.grains;
    if (s.rules->shows_line_of_sight() && !s.done)
      for (int id : line_of_sight()) sight[id] = 1;
  }
  for (size_t i = 0; i < s.bodies.size(); ++i) {
    const b2Body* b = s.bodies[i];
    if (!b) continue;
    GrainState g;
    g.id = int(i);
    g.x = b->GetPosition().x;
    g.y = b->GetPosition().y;
    g.angle = b->GetAngle();
    g.speed = b->GetLinearVelocity().Length();
    g.vx = b->GetLinearVelocity().x;
    g.vy = b->GetLinearVelocity().y;
    g.omega = b->GetAngularVelocity();
    g.contacts = contacts[i];
    g.in_arch = in_arch[i];
    g.passed = s.passed[i];
    g.line_of_sight = sight[i];
    f.grains.push_back(g);
  }
  return f;
}

}  // namespace clogbox
