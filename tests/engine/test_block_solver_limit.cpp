// Box2D 2.1's block-solver limit, emulated (block_solver_limit.h): the condition number of a
// two-point contact computed as Box2D computes it, hand-built contacts cut or kept as Box2D 2.1
// would, and the knob reaching the silo's world.
#include <gtest/gtest.h>

#include <cmath>

#include "block_solver_limit.h"
#include "clogbox/simulation.h"
#include "grain_pile.h"
#include "silo_world.h"
#include "test_helpers.h"

using namespace clogbox;

namespace {

// A unit square (side 1, density 1) resting on a static 4 x 1 slab whose top face is y = 0,
// its centre `offset` along x from the slab's right end, so that the two faces overlap over
// 0.5 - offset of the square's side (0.5 - offset = overlap; offset -0.5 puts it fully on).
struct TwoFaces {
  b2World world{b2Vec2(0, -10)};
  b2Body* square = nullptr;
  explicit TwoFaces(float overlap) {
    b2BodyDef ground_def;
    b2Body* ground = world.CreateBody(&ground_def);
    b2PolygonShape slab;
    slab.SetAsBox(2, 0.5f, b2Vec2(0, -0.5f), 0);
    ground->CreateFixture(&slab, 0);
    b2BodyDef def;
    def.type = b2_dynamicBody;
    // Resting on the slab (its skin included) with `overlap` of its bottom face over the slab.
    def.position.Set(2 + 0.5f - overlap, 0.5f + 2 * b2_polygonRadius - 0.5f * b2_linearSlop);
    square = world.CreateBody(&def);
    b2PolygonShape box;
    box.SetAsBox(0.5f, 0.5f);
    square->CreateFixture(&box, 1);
  }
  // One step (under `listener`, if any, as Box2D's PreSolve callback); the touching contact.
  b2Contact* step(b2ContactListener* listener = nullptr) {
    if (listener) world.SetContactListener(listener);
    world.Step(1.0f / 600, 8, 3);
    return contact();
  }
  b2Contact* contact() {
    for (b2Contact* c = world.GetContactList(); c; c = c->GetNext())
      if (c->IsTouching()) return c;
    return nullptr;
  }
};

// k11^2 / det(K): the number Box2D compares with its limit.
double condition(const BlockSystem& k) {
  return double(k.k11) * k.k11 / (double(k.k11) * k.k22 - double(k.k12) * k.k12);
}

}  // namespace

TEST(BlockSolverLimit, FacesThatOverlapFullyAreAWellConditionedBlock) {
  TwoFaces s(1.0f);
  b2Contact* c = s.step();
  ASSERT_NE(c, nullptr);
  ASSERT_EQ(c->GetManifold()->pointCount, 2);
  // A static slab: K = m^-1 + I^-1 rn_i rn_j with rn = -0.5 and +0.5 (points at the corners),
  // I = m / 6: k11 = k22 = 2.5 / m, k12 = -0.5 / m, condition 6.25 / 6 = 1.04.
  EXPECT_NEAR(condition(block_system(*c)), 6.25 / 6, 0.05);
  EXPECT_TRUE(block_system(*c).solvable_under(100));
}

TEST(BlockSolverLimit, ASliverOfOverlapIsCutUnderBox2D21sLimitOnly) {
  // Overlap 0.05: Box2D clips the contact to the reference face widened by both skins
  // (2 b2_polygonRadius), so the points lie 0.07 apart: rn = -0.5 and -0.43, condition
  // 2.5^2 / (6 * 0.07^2) = 213, between 2.1's 100 and 2.4's 1000: Box2D 2.4 solves it as a
  // block, Box2D 2.1 at one point.
  TwoFaces stock(0.05f);
  b2Contact* c = stock.step();
  ASSERT_NE(c, nullptr);
  ASSERT_EQ(c->GetManifold()->pointCount, 2);
  const BlockSystem k = block_system(*c);
  const double span = 0.05 + 2 * b2_polygonRadius;
  EXPECT_NEAR(condition(k), 2.5 * 2.5 / (6 * span * span), 10);
  EXPECT_TRUE(k.solvable_under(kBox2DBlockSolverLimit));
  EXPECT_FALSE(k.solvable_under(100));

  TwoFaces old(0.05f);
  BlockSolverLimit limit(100);
  b2Contact* cut = old.step(&limit);
  ASSERT_NE(cut, nullptr);
  EXPECT_EQ(cut->GetManifold()->pointCount, 1);
  EXPECT_EQ(limit.cuts(), 1);

  // The full overlap keeps both points under the same listener.
  TwoFaces full(1.0f);
  BlockSolverLimit keep(100);
  b2Contact* kept = full.step(&keep);
  ASSERT_NE(kept, nullptr);
  EXPECT_EQ(kept->GetManifold()->pointCount, 2);
  EXPECT_EQ(keep.cuts(), 0);
}

TEST(BlockSolverLimit, ContactsWorseThanBox2DsOwnLimitAreLeftToBox2D) {
  TwoFaces s(0.01f);  // points 0.03 apart, condition 1157: Box2D cuts it in its own solver
  BlockSolverLimit limit(100);
  b2Contact* c = s.step(&limit);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->GetManifold()->pointCount, 2);
  EXPECT_FALSE(block_system(*c).solvable_under(kBox2DBlockSolverLimit));
  EXPECT_EQ(limit.cuts(), 0);
}

TEST(BlockSolverLimit, TheKnobReachesTheSiloWorldOnlyBelowBox2DsOwn) {
  Config c = small_silo(Shape::kHeptagon, 3);
  EXPECT_EQ(c.block_solver_limit, 1000);
  auto listener = [](const SiloWorld& w) { return w.contact_rules().find<BlockSolverLimit>(); };
  SiloWorld stock(c, c.height);
  EXPECT_EQ(listener(stock), nullptr);
  c.block_solver_limit = 100;
  SiloWorld old(c, c.height);
  const BlockSolverLimit* limit = listener(old);
  ASSERT_NE(limit, nullptr);
  // Heptagons poured onto the base: some of their side-to-side contacts begin as slivers.
  pour_staggered_rows(old);
  EXPECT_GT(limit->cuts(), 0);
}

TEST(BlockSolverLimit, AnAvalancheUnderBox2D21sLimitIsItsOwnAndRepeats) {
  Config c = small_silo(Shape::kSquare, 3);
  const RunResult stock = run_avalanche(c, 5);
  c.block_solver_limit = 100;
  const RunResult a = run_avalanche(c, 5), b = run_avalanche(c, 5);
  EXPECT_EQ(a.s + a.remaining, c.grains);
  EXPECT_EQ(a.s, b.s);
  EXPECT_EQ(a.state_hash, b.state_hash);  // bit for bit
  EXPECT_EQ(a.arch.grains, b.arch.grains);
  // The settled packing already differs: its final positions, hashed, are not the stock ones.
  EXPECT_NE(a.state_hash, stock.state_hash);
}

TEST(BlockSolverLimit, DisksHaveNoSideToSideContactsAndAreLeftBitForBit) {
  // Disk-disk and disk-wall contacts have one point: nothing for the limit to cut.
  Config c = small_silo(Shape::kDisk, 3);
  const RunResult stock = run_avalanche(c, 7);
  c.block_solver_limit = 100;
  const RunResult old = run_avalanche(c, 7);
  EXPECT_EQ(old.state_hash, stock.state_hash);
  EXPECT_EQ(old.s, stock.s);
}
