// Box2D 2.2's choice of a polygon contact's reference face, emulated (reference_face.h): the
// manifold rebuilt on Box2D's own face is Box2D's, the two rules part where two faces are nearly
// parallel, a contact is rebuilt on the old rule's face in a world step, and the knob reaches the
// silo's world.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "block_solver_limit.h"
#include "clogbox/simulation.h"
#include "grain_pile.h"
#include "reference_face.h"
#include "silo_world.h"
#include "test_helpers.h"

using namespace clogbox;

namespace {

// A regular polygon of `sides` and circumradius r, with Box2D's stock skin.
b2PolygonShape regular(int sides, float r) {
  b2Vec2 v[b2_maxPolygonVertices];
  for (int i = 0; i < sides; ++i) {
    const float a = 2.0f * b2_pi * static_cast<float>(i) / static_cast<float>(sides);
    v[i].Set(r * std::cos(a), r * std::sin(a));
  }
  b2PolygonShape p;
  p.Set(v, sides);
  return p;
}

void expect_same_manifold(const b2Manifold& m, const b2Manifold& box2d) {
  ASSERT_EQ(m.pointCount, box2d.pointCount);
  EXPECT_EQ(m.type, box2d.type);
  EXPECT_FLOAT_EQ(m.localNormal.x, box2d.localNormal.x);
  EXPECT_FLOAT_EQ(m.localNormal.y, box2d.localNormal.y);
  EXPECT_FLOAT_EQ(m.localPoint.x, box2d.localPoint.x);
  EXPECT_FLOAT_EQ(m.localPoint.y, box2d.localPoint.y);
  for (int i = 0; i < m.pointCount; ++i) {
    EXPECT_EQ(m.points[i].id.key, box2d.points[i].id.key);
    EXPECT_NEAR(m.points[i].localPoint.x, box2d.points[i].localPoint.x, 1e-6);
    EXPECT_NEAR(m.points[i].localPoint.y, box2d.points[i].localPoint.y, 1e-6);
  }
}

// Square A (side 1) at the origin; a wider square B (side 1.2) above it, turned by `angle`, its
// centre `gap` above where its lowest corner would touch A's top face. B's bottom face then
// spans A's top: tilted by a small angle, B's face is the better separated by 0.1 angle.
struct StackedSquares {
  b2PolygonShape a, b;
  b2Transform xa, xb;
  StackedSquares(float angle, float gap) {
    a.SetAsBox(0.5f, 0.5f);
    b.SetAsBox(0.6f, 0.6f);
    xa.SetIdentity();
    const float reach = 0.6f * (std::cos(angle) + std::sin(std::fabs(angle)));  // centre to corner
    xb.Set(b2Vec2(0.0f, 0.5f + reach + gap), angle);
  }
  b2Manifold box2d() const {
    b2Manifold m;
    b2CollidePolygons(&m, &a, xa, &b, xb);
    return m;
  }
};

// A pose of two nearly parallel faces that Box2D 2.4 builds on B's face and 2.2 on A's: found by
// a scan of small tilts at a resting overlap.
bool find_parting_pose(float* angle_out) {
  for (int k = 1; k <= 200; ++k) {
    const float angle = 1e-4f * static_cast<float>(k);
    const StackedSquares s(angle, -0.004f);
    const b2Manifold m = s.box2d();
    if (m.pointCount == 0) continue;
    const ReferenceFaceChoice old = hill_climb_reference_face(s.a, s.xa, s.b, s.xb);
    if (manifold_face(m).on_b && !old.separated && !old.on_b) {
      *angle_out = angle;
      return true;
    }
  }
  return false;
}

}  // namespace

TEST(ReferenceFace, AManifoldBuiltOnBox2DsOwnFaceIsBox2DsManifold) {
  // Random poses of touching polygons of several shapes: rebuilt on the face Box2D chose, the
  // manifold is Box2D's, point for point, feature ids included.
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const int sides[] = {3, 4, 5, 6, 7, 8};
  int touching = 0, on_b = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const b2PolygonShape a = regular(sides[trial % 6], 0.6f);
    const b2PolygonShape b = regular(sides[(trial / 6) % 6], 0.6f);
    b2Transform xa, xb;
    xa.Set(b2Vec2(0, 0), 2 * b2_pi * unit(rng));
    const float dir = 2 * b2_pi * unit(rng), dist = 0.9f + 0.3f * unit(rng);
    xb.Set(b2Vec2(dist * std::cos(dir), dist * std::sin(dir)), 2 * b2_pi * unit(rng));
    b2Manifold box2d;
    b2CollidePolygons(&box2d, &a, xa, &b, xb);
    if (box2d.pointCount == 0) continue;
    ++touching;
    on_b += box2d.type == b2Manifold::e_faceB;
    expect_same_manifold(manifold_on_face(a, xa, b, xb, manifold_face(box2d)), box2d);
  }
  EXPECT_GT(touching, 500);  // the poses do touch, on both polygons' faces
  EXPECT_GT(on_b, 100);
  EXPECT_LT(on_b, touching - 100);
}

TEST(ReferenceFace, TheRulesAgreeOnFacesThatAreNotNearlyParallel) {
  // A square standing on its corner: its faces are 45 degrees from A's top, and both rules take
  // A's top face, the one of greatest separation.
  const StackedSquares s(0.25f * b2_pi, -0.004f);
  const b2Manifold m = s.box2d();
  ASSERT_GT(m.pointCount, 0);
  const ReferenceFaceChoice old = hill_climb_reference_face(s.a, s.xa, s.b, s.xb);
  EXPECT_FALSE(old.separated);
  EXPECT_TRUE(old.same_face(manifold_face(m)));
  // Apart by more than the two skins: both find no contact.
  const StackedSquares apart(0.3f, 0.05f);
  EXPECT_EQ(apart.box2d().pointCount, 0);
  EXPECT_TRUE(hill_climb_reference_face(apart.a, apart.xa, apart.b, apart.xb).separated);
}

TEST(ReferenceFace, NearlyParallelFacesCanPartTheRules) {
  // B's bottom face tilted by under a hundredth of a radian: its separation beats A's by more than
  // 2.4's tolerance (0.0005) and less than 2.2's (0.02 |s| + 0.001), about 0.001 here.
  float angle = 0;
  ASSERT_TRUE(find_parting_pose(&angle));
  const StackedSquares s(angle, -0.004f);
  const ReferenceFaceChoice old = hill_climb_reference_face(s.a, s.xa, s.b, s.xb);
  EXPECT_EQ(old.face, 2);  // SetAsBox's top face of A: vertices 2 (0.5, 0.5) and 3 (-0.5, 0.5)
  const b2Manifold rebuilt = manifold_on_face(s.a, s.xa, s.b, s.xb, old);
  ASSERT_EQ(rebuilt.pointCount, 2);
  EXPECT_EQ(rebuilt.type, b2Manifold::e_faceA);
  EXPECT_FLOAT_EQ(rebuilt.localNormal.y, 1.0f);  // A's top face, in A's frame
  // B's face, wider than A's, is clipped at A's side planes widened by the two skins (0.02): the
  // points lie on it at x = -0.52 and 0.52, within the skins of A's top face.
  for (int i = 0; i < 2; ++i) {
    const b2Vec2 p = b2Mul(s.xb, rebuilt.points[i].localPoint);
    EXPECT_NEAR(std::fabs(p.x), 0.5f + 2 * b2_polygonRadius, 1e-4f);
    EXPECT_NEAR(p.y, 0.5f, 0.01f);
  }
  EXPECT_LT(
      b2Mul(s.xb, rebuilt.points[0].localPoint).x * b2Mul(s.xb, rebuilt.points[1].localPoint).x,
      0);  // one at each end
}

TEST(ReferenceFace, AStepRebuildsTheContactOnTheOldRulesFaceAndKeepsItsImpulses) {
  float angle = 0;
  ASSERT_TRUE(find_parting_pose(&angle));
  b2World world(b2Vec2(0, -10));
  b2BodyDef ground_def;
  b2Body* ground = world.CreateBody(&ground_def);
  b2PolygonShape slab;
  slab.SetAsBox(0.5f, 0.5f);
  ground->CreateFixture(&slab, 0);
  const StackedSquares s(angle, -0.004f);
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = s.xb.p;
  def.angle = angle;
  b2Body* square = world.CreateBody(&def);
  square->CreateFixture(&s.b, 1);
  HillClimbReferenceFace rule;
  world.SetContactListener(&rule);
  world.Step(1.0f / 600, 8, 3);
  const b2Contact* c = world.GetContactList();
  ASSERT_NE(c, nullptr);
  ASSERT_TRUE(c->IsTouching());
  EXPECT_EQ(rule.polygon_contacts(), 1);
  EXPECT_EQ(rule.rebuilt(), 1);
  EXPECT_EQ(c->GetManifold()->type, b2Manifold::e_faceA);
  EXPECT_EQ(c->GetFixtureA()->GetBody(), ground);  // so face A is the slab's top
  // The solver pushed on the rebuilt points: their impulses are what it stored.
  EXPECT_GT(c->GetManifold()->points[0].normalImpulse + c->GetManifold()->points[1].normalImpulse,
            0.0f);
}

TEST(ReferenceFace, TheKnobReachesTheSiloWorldAndChangesContactsOfPiledHeptagons) {
  Config c = small_silo(Shape::kHeptagon, 3);
  EXPECT_EQ(c.reference_face, ReferenceFace::kGlobal);
  SiloWorld stock(c, c.height);
  EXPECT_TRUE(stock.contact_rules().empty());
  c.reference_face = ReferenceFace::kHillClimb;
  c.block_solver_limit = 100;
  SiloWorld old(c, c.height);
  const HillClimbReferenceFace* rule = old.contact_rules().find<HillClimbReferenceFace>();
  ASSERT_NE(rule, nullptr);
  EXPECT_NE(old.contact_rules().find<BlockSolverLimit>(), nullptr);  // the two rules together
  pour_staggered_rows(old);
  EXPECT_GT(rule->polygon_contacts(), 10000);
  EXPECT_GT(rule->rebuilt(), 0);
  // A small share: the rules part on nearly parallel faces only.
  EXPECT_LT(rule->rebuilt(), rule->polygon_contacts() / 10);
}

TEST(ReferenceFace, AnAvalancheUnderTheOldRuleIsItsOwnAndRepeats) {
  Config c = small_silo(Shape::kSquare, 3);
  const RunResult stock = run_avalanche(c, 5);
  c.reference_face = ReferenceFace::kHillClimb;
  const RunResult a = run_avalanche(c, 5), b = run_avalanche(c, 5);
  EXPECT_EQ(a.s + a.remaining, c.grains);
  EXPECT_EQ(a.s, b.s);
  EXPECT_EQ(a.state_hash, b.state_hash);  // bit for bit
  EXPECT_NE(a.state_hash, stock.state_hash);
}

TEST(ReferenceFace, DisksHaveNoPolygonContactsAndAreLeftBitForBit) {
  Config c = small_silo(Shape::kDisk, 3);
  const RunResult stock = run_avalanche(c, 7);
  c.reference_face = ReferenceFace::kHillClimb;
  c.walls = WallModel::kEdge;  // edge walls: no polygon at all
  const RunResult old = run_avalanche(c, 7);
  EXPECT_EQ(old.state_hash, stock.state_hash);
  EXPECT_EQ(old.s, stock.s);
}
