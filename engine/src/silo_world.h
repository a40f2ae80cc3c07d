// The Box2D world of one silo, in units of d: the box (side walls and a base that is one segment
// while closed and two once the aperture opens) and the grains. Knows nothing of phases or rules.
#pragma once

#include <box2d/box2d.h>

#include <memory>
#include <vector>

#include "clogbox/config.h"
#include "clogbox/geometry.h"
#include "contact_rules.h"
#include "position_tolerance.h"
#include "shapes/grain_shape.h"

namespace clogbox {

// What a fixture of the box is, stored in its user data.
enum class WallPart : uintptr_t { kNone = 0, kLeftWall, kRightWall, kBase, kBaseLeft, kBaseRight };

class SiloWorld {
 public:
  SiloWorld(const Config& config, double wall_top);
  SiloWorld(const SiloWorld&) = delete;
  SiloWorld& operator=(const SiloWorld&) = delete;

  b2World& world() { return *world_; }
  const b2World& world() const { return *world_; }
  const Config& config() const { return config_; }
  const GrainGeometry& geometry() const { return shape_->geometry(); }
  const GrainShape& grain_shape() const { return *shape_; }
  // The emulated rules of older Box2D releases this world applies (none by default).
  const ContactRules& contact_rules() const { return contact_rules_; }

  // Creates grain `id` at rest. Ids are assigned by the caller in fill order.
  b2Body* add_grain(int id, float x, float y, float angle);
  void remove_grain(b2Body* body);
  static int grain_id(const b2Body* body);  // -1 for the box
  static WallPart wall_part(const b2Fixture* fixture);

  void open_aperture();
  bool aperture_open() const { return open_; }
  double wall_top() const { return wall_top_; }
  b2Body* box() { return box_; }
  const b2Body* box() const { return box_; }
  // Side walls and base as segments (for frames): x0,y0,x1,y1 each.
  std::vector<b2Vec2> wall_segments() const;

  void step();
  // What the emulated position tolerance did in the last step (nothing at Box2D's own).
  const TighteningResult& last_tightening() const { return last_tightening_; }

 private:
  // A wall piece whose inner face is the segment a-b: an edge, or a box behind it (Config::walls).
  b2Fixture* add_segment(b2Vec2 a, b2Vec2 b, WallPart part);
  static constexpr float kWallThickness = 2.0f;  // box walls, in d: thicker than any grain

  struct Segment {
    const b2Fixture* fixture;
    b2Vec2 a, b;  // the inner face, in the box's frame
  };
  std::vector<Segment> segments_;

  Config config_;
  std::unique_ptr<GrainShape> shape_;
  double wall_top_;
  // Before world_, so that it outlives the world that calls it (contact_rules.h).
  ContactRules contact_rules_;
  std::unique_ptr<b2World> world_;
  b2Body* box_ = nullptr;
  b2Fixture* base_ = nullptr;
  bool open_ = false;
  float dt_;
  TighteningResult last_tightening_;
};

}  // namespace clogbox
