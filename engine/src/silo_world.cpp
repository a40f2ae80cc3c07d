#include "silo_world.h"

#include <algorithm>

#include "block_solver_limit.h"
#include "clogbox/protocol.h"
#include "memory_policy.h"
#include "position_tolerance.h"
#include "reference_face.h"

namespace clogbox {

SiloWorld::SiloWorld(const Config& config, double wall_top)
    : config_(config),
      // Box2D's own skin is 0.01 (stock); Config::polygon_skin makes it a knob.
      shape_(make_grain_shape(config.shape, config.criterion,
                              static_cast<float>(config.polygon_skin))),
      wall_top_(wall_top),
      dt_(static_cast<float>(config.dt())) {
  apply_default_memory_policy();  // Box2D's per-step arrays stay with the process (memory.h)
  // One Box2D length unit is one grain diameter (docs/physics.md, "Units"), so gravity is g/d.
  world_ = std::make_unique<b2World>(b2Vec2(0.0f, -static_cast<float>(config.gravity_units())));
  // Continuous collision keeps fast grains from tunnelling through the walls; off only as a knob.
  world_->SetContinuousPhysics(config.continuous);
  world_->SetAllowSleeping(config.sleep);
  world_->SetWarmStarting(config.warm_starting);
  // Box2D 2.4's own rules need no listener, so the defaults are bit for bit what Box2D alone does.
  if (config.reference_face == ReferenceFace::kHillClimb)
    contact_rules_.add(std::make_unique<HillClimbReferenceFace>());
  if (config.block_solver_limit < kBox2DBlockSolverLimit)
    contact_rules_.add(
        std::make_unique<BlockSolverLimit>(static_cast<float>(config.block_solver_limit)));
  if (!contact_rules_.empty()) world_->SetContactListener(&contact_rules_);

  b2BodyDef box_def;
  // The tap protocol moves the box, so it is kinematic there; otherwise static.
  box_def.type = protocol_info(config.protocol).moving_silo ? b2_kinematicBody : b2_staticBody;
  box_ = world_->CreateBody(&box_def);
  const float w = static_cast<float>(config.width);
  const float top = static_cast<float>(wall_top);
  add_segment({0.0f, 0.0f}, {0.0f, top}, WallPart::kLeftWall);
  add_segment({w, 0.0f}, {w, top}, WallPart::kRightWall);
  base_ = add_segment({0.0f, 0.0f}, {w, 0.0f}, WallPart::kBase);
}

b2Fixture* SiloWorld::add_segment(b2Vec2 a, b2Vec2 b, WallPart part) {
  b2EdgeShape edge;
  b2PolygonShape slab;
  b2FixtureDef def;
  if (config_.walls == WallModel::kEdge) {
    edge.SetTwoSided(a, b);
    edge.m_radius = static_cast<float>(config_.polygon_skin);
    def.shape = &edge;
  } else {
    // A polygon box of kWallThickness behind the segment, its inner face on the segment. Side
    // walls reach down past the base and the base pieces out past the side walls, so the corners
    // are closed and the aperture's edges are the boxes' square corners.
    constexpr float t = kWallThickness;
    b2Vec2 lo(std::min(a.x, b.x), std::min(a.y, b.y)), hi(std::max(a.x, b.x), std::max(a.y, b.y));
    switch (part) {
      case WallPart::kLeftWall:
        lo = {lo.x - t, lo.y - t};
        break;
      case WallPart::kRightWall:
        lo.y -= t;
        hi.x += t;
        break;
      case WallPart::kBase:
        lo = {lo.x - t, lo.y - t};
        hi.x += t;
        break;
      case WallPart::kBaseLeft:
        lo = {lo.x - t, lo.y - t};
        break;
      case WallPart::kBaseRight:
        lo.y -= t;
        hi.x += t;
        break;
      case WallPart::kNone:
        break;
    }
    slab.SetAsBox(0.5f * (hi.x - lo.x), 0.5f * (hi.y - lo.y), 0.5f * (lo + hi), 0.0f);
    slab.m_radius = static_cast<float>(config_.polygon_skin);
    def.shape = &slab;
  }
  def.friction = static_cast<float>(config_.friction);
  def.restitution = static_cast<float>(config_.restitution);
  def.restitutionThreshold = static_cast<float>(config_.restitution_threshold_units());
  def.userData.pointer = static_cast<uintptr_t>(part);
  b2Fixture* f = box_->CreateFixture(&def);
  segments_.push_back({f, a, b});
  return f;
}

b2Body* SiloWorld::add_grain(int id, float x, float y, float angle) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position.Set(x, y);
  def.angle = angle;
  def.userData.pointer = static_cast<uintptr_t>(id) + 1;  // 0 means "not a grain"
  b2Body* body = world_->CreateBody(&def);
  b2FixtureDef fd;
  // Density per d^2 so that masses come out in kg; the dynamics do not depend on it.
  fd.density = static_cast<float>(config_.density * config_.grain_size * config_.grain_size);
  fd.friction = static_cast<float>(config_.friction);
  fd.restitution = static_cast<float>(config_.restitution);
  fd.restitutionThreshold = static_cast<float>(config_.restitution_threshold_units());
  for (const b2Shape* part : shape_->box2d_shapes()) {
    fd.shape = part;
    body->CreateFixture(&fd);
  }
  return body;
}

void SiloWorld::remove_grain(b2Body* body) { world_->DestroyBody(body); }

int SiloWorld::grain_id(const b2Body* body) {
  return static_cast<int>(const_cast<b2Body*>(body)->GetUserData().pointer) -
         1;  // 2.4 has no const getter
}

WallPart SiloWorld::wall_part(const b2Fixture* fixture) {
  return static_cast<WallPart>(const_cast<b2Fixture*>(fixture)->GetUserData().pointer);
}

void SiloWorld::open_aperture() {
  if (open_) return;
  box_->DestroyFixture(base_);
  segments_.erase(std::remove_if(segments_.begin(), segments_.end(),
                                 [&](const Segment& seg) { return seg.fixture == base_; }),
                  segments_.end());
  base_ = nullptr;
  const float w = static_cast<float>(config_.width);
  const float half = static_cast<float>(config_.aperture / 2);
  const float c = w / 2;
  add_segment({0.0f, 0.0f}, {c - half, 0.0f}, WallPart::kBaseLeft);
  add_segment({c + half, 0.0f}, {w, 0.0f}, WallPart::kBaseRight);
  open_ = true;
  // Grains resting on the base may be asleep; they must feel the base vanish.
  for (b2Body* b = world_->GetBodyList(); b; b = b->GetNext())
    if (b->GetType() == b2_dynamicBody) b->SetAwake(true);
}

std::vector<b2Vec2> SiloWorld::wall_segments() const {
  std::vector<b2Vec2> out;
  const b2Vec2 offset = box_->GetPosition();
  // Newest first, the order of Box2D's fixture list (frames have always listed walls so).
  for (auto seg = segments_.rbegin(); seg != segments_.rend(); ++seg) {
    out.push_back(seg->a + offset);
    out.push_back(seg->b + offset);
  }
  return out;
}

void SiloWorld::step() {
  world_->Step(dt_, config_.velocity_iterations, config_.position_iterations);
  // Box2D ran at least one pass of its own: at most position-iterations in all.
  if (config_.position_tolerance < kBox2DPositionTolerance)
    last_tightening_ = tighten_positions(*world_, static_cast<float>(config_.position_tolerance),
                                         std::max(0, config_.position_iterations - 1));
}

}  // namespace clogbox
