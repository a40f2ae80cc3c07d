// Box2D 2.1's position-solver tolerance, emulated after the step (position_tolerance.h): the
// passes on a disk sunk into the base follow Baumgarte's correction step by step and stop where
// the tolerance says, Box2D's own tolerance adds nothing, and the knob reaches the silo's world
// and its avalanches.
#include <gtest/gtest.h>

#include <cmath>

#include "clogbox/simulation.h"
#include "grain_pile.h"
#include "position_tolerance.h"
#include "silo_world.h"
#include "test_helpers.h"

using namespace clogbox;

namespace {

// A disk of diameter 1 sunk `depth_slops` linear slops into a static edge (Box2D's stock skin),
// without gravity, after one Box2D step with one position pass. That pass saw the sinking,
// Box2D 2.4 stopped after it (shallower than 3 slops), and lifted the disk by Baumgarte's 0.2 of
// the depth beyond one slop.
struct SunkDisk {
  b2World world{b2Vec2(0, 0)};
  b2Body* disk = nullptr;
  explicit SunkDisk(float depth_slops) {
    b2BodyDef ground_def;
    b2Body* ground = world.CreateBody(&ground_def);
    b2EdgeShape edge;
    edge.SetTwoSided({-5, 0}, {5, 0});
    ground->CreateFixture(&edge, 0);
    b2BodyDef d;
    d.type = b2_dynamicBody;
    d.position.Set(0, 0.5f + edge.m_radius - depth_slops * b2_linearSlop);
    disk = world.CreateBody(&d);
    b2CircleShape circle;
    circle.m_radius = 0.5f;
    disk->CreateFixture(&circle, 1);
    world.Step(1.0f / 600, 1, 1);
  }
};

// Baumgarte's correction of one contact point, in slops: depth s becomes s - 0.2 (s + 1).
float corrected(float s) { return s - 0.2f * (s + 1); }

}  // namespace

TEST(PositionTolerance, PassesFollowBaumgartesCorrectionUntilTheToleranceIsMet) {
  SunkDisk scene(2.5f);
  const float after_box2d = corrected(-2.5f);  // -2.2
  EXPECT_NEAR(deepest_solved_contact(scene.world), after_box2d, 1e-3);
  // 2.1's tolerance: passes see -2.2, -1.96, -1.77, -1.61 (each deeper than 1.5 slops, so go on)
  // and -1.49 (within: stop after correcting it once more).
  const TighteningResult r = tighten_positions(scene.world, 1.5f, 19);
  float s = after_box2d;
  int passes = 0;
  for (; passes < 19; ++passes) {
    const float seen = s;
    s = corrected(s);
    if (seen >= -1.5f) break;
  }
  EXPECT_EQ(r.passes, passes + 1);
  EXPECT_EQ(r.passes, 5);
  EXPECT_NEAR(r.deepest_before, after_box2d, 1e-3);
  EXPECT_NEAR(r.deepest_last_pass, -1.4915f, 1e-3);
  EXPECT_NEAR(deepest_solved_contact(scene.world), s, 1e-3);  // the disk was moved: -1.39
  EXPECT_NEAR(scene.disk->GetPosition().x, 0, 1e-6);          // straight up, no turn
  EXPECT_NEAR(scene.disk->GetAngle(), 0, 1e-6);
}

TEST(PositionTolerance, BoxTwoDsOwnToleranceAddsNothingAndTheCapBinds) {
  SunkDisk scene(2.5f);
  const b2Vec2 before = scene.disk->GetPosition();
  const TighteningResult own = tighten_positions(scene.world, 3.0f, 19);
  EXPECT_EQ(own.passes, 0);
  EXPECT_EQ(scene.disk->GetPosition().y, before.y);  // untouched, bit for bit
  const TighteningResult capped = tighten_positions(scene.world, 1.5f, 2);
  EXPECT_EQ(capped.passes, 2);
  EXPECT_NEAR(capped.deepest_last_pass, corrected(-2.2f), 1e-3);  // the second pass saw -1.96
  EXPECT_NEAR(deepest_solved_contact(scene.world), corrected(corrected(-2.2f)), 1e-3);
}

TEST(PositionTolerance, TheKnobReachesTheSiloWorldAndTightensAFallingPile) {
  Config c = small_silo(Shape::kHeptagon, 3);
  EXPECT_EQ(c.position_tolerance, kBox2DPositionTolerance);
  c.position_tolerance = 1.5;
  SiloWorld silo(c, c.height);
  pour_staggered_rows(silo, 0);  // the grains placed, not yet stepped
  int tightened = 0;
  for (int i = 0; i < 1500; ++i) {
    silo.step();
    const TighteningResult& r = silo.last_tightening();
    EXPECT_LE(r.passes, c.position_iterations - 1);
    if (r.passes == 0) {
      // Nothing was deeper than the tolerance after Box2D's passes.
      EXPECT_GE(r.deepest_before, -1.5f) << "step " << i;
      continue;
    }
    ++tightened;
    // The passes lifted the deepest contact Box2D had left.
    EXPECT_GT(deepest_solved_contact(silo.world()), r.deepest_before) << "step " << i;
    if (r.passes < c.position_iterations - 1) {
      EXPECT_GE(r.deepest_last_pass, -1.5f);
    }
  }
  // Landing grains sink deeper than 1.5 slops in some steps, not in most.
  EXPECT_GT(tightened, 10);
  EXPECT_LT(tightened, 1500 / 2);
}

TEST(PositionTolerance, AnAvalancheUnderTheOldToleranceIsItsOwnAndRepeats) {
  Config c = small_silo(Shape::kHeptagon, 3);
  const RunResult stock = run_avalanche(c, 5);
  c.position_tolerance = 1.5;
  const RunResult a = run_avalanche(c, 5), b = run_avalanche(c, 5);
  EXPECT_EQ(a.s + a.remaining, c.grains);  // no grain lost to the extra passes
  EXPECT_EQ(a.s, b.s);
  EXPECT_EQ(a.state_hash, b.state_hash);  // bit for bit
  EXPECT_NE(a.state_hash, stock.state_hash);
}
