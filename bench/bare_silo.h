// The engine's silo built and stepped with bare Box2D calls, for the programs that compare the
// engine with Box2D itself (bench_engine.cpp) or look inside Box2D's solver while the silo runs
// (probe_position_exit.cpp). The default physics only: edge walls, no emulated contact rule.
#pragma once

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "clogbox/config.h"
#include "clogbox/geometry.h"
#include "clogbox/simulation.h"

namespace clogbox::bench {

// The same scene as SiloWorld, built with bare Box2D calls.
struct BareWorld {
  b2World world;
  std::vector<b2Body*> bodies;
  b2Body* box;
  explicit BareWorld(const Config& c, const Packing& p)
      : world(b2Vec2(0, -float(c.gravity_units()))) {
    b2BodyDef bd;
    box = world.CreateBody(&bd);
    const float w = float(c.width), top = float(std::max(p.wall_top, c.height));
    const float half = float(c.aperture / 2), xc = w / 2;
    auto edge = [&](b2Vec2 a, b2Vec2 b) {
      b2EdgeShape e;
      e.SetTwoSided(a, b);
      b2FixtureDef fd;
      fd.shape = &e;
      fd.friction = float(c.friction);
      fd.restitution = float(c.restitution);
      return box->CreateFixture(&fd);
    };
    edge({0, 0}, {0, top});
    edge({w, 0}, {w, top});
    // The closed base, then the opening, in the engine's order: Box2D reuses the freed
    // broad-phase proxy, so any other history orders the contacts differently and the two
    // (chaotic) trajectories would part after a few steps.
    b2Fixture* base = edge({0, 0}, {w, 0});
    const GrainGeometry g = make_grain_geometry(c.shape, c.criterion);
    b2PolygonShape poly;
    b2CircleShape circle;
    circle.m_radius = 0.5f;
    if (!g.round) {
      b2Vec2 v[b2_maxPolygonVertices];
      const int n = static_cast<int>(g.local_vertices.size());
      for (int i = 0; i < n; ++i)
        v[i].Set(float(g.local_vertices[i].x), float(g.local_vertices[i].y));
      poly.Set(v, n);
    }
    for (const Packing::Body& pb : p.bodies) {
      b2BodyDef d;
      d.type = b2_dynamicBody;
      d.position.Set(pb.x, pb.y);
      d.angle = pb.angle;
      b2Body* b = world.CreateBody(&d);
      b2FixtureDef fd;
      fd.shape = g.round ? static_cast<b2Shape*>(&circle) : &poly;
      fd.density = float(c.density * c.grain_size * c.grain_size);
      fd.friction = float(c.friction);
      fd.restitution = float(c.restitution);
      b->CreateFixture(&fd);
      bodies.push_back(b);
    }
    box->DestroyFixture(base);
    edge({0, 0}, {xc - half, 0});
    edge({xc + half, 0}, {w, 0});
  }
  void step(const Config& c) {
    world.Step(float(c.dt()), c.velocity_iterations, c.position_iterations);
  }
};

// The protocol's discharge with bare Box2D: count grains crossing the base, drop them below,
// stop after clog_timeout without a pass (or when everything sleeps, as the engine does).
// `after_step(world)` sees the world after every step (the probes measure it there).
template <typename AfterStep = void (*)(b2World&)>
int64_t bare_discharge(
    const Config& c, const Packing& p, AfterStep after_step = [](b2World&) {}) {
  BareWorld bw(c, p);
  std::vector<char> passed(bw.bodies.size(), 0);
  const int64_t window = int64_t(std::ceil(c.clog_timeout / c.dt() - 1e-9));
  int64_t step = 0, last = 0;
  for (;;) {
    bw.step(c);
    after_step(bw.world);
    ++step;
    bool awake = false;
    for (size_t i = 0; i < bw.bodies.size(); ++i) {
      b2Body* b = bw.bodies[i];
      if (!b) continue;
      const float y = b->GetPosition().y;
      if (!passed[i] && y < 0) passed[i] = 1, last = step;
      if (y < -3) {
        bw.world.DestroyBody(b);
        bw.bodies[i] = nullptr;
      } else if (!passed[i] && b->IsAwake()) {
        awake = true;
      }
    }
    if (step - last >= window || !awake) return step;
  }
}

}  // namespace clogbox::bench
