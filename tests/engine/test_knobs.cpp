// The modelling knobs (docs/fidelity.md) change what they claim, seen in the Box2D world itself:
// box walls are polygon fixtures, sleeping off means no body ever sleeps, each settle rule stops
// where it says, the fills differ, and the solver switches reach Box2D.
#include <gtest/gtest.h>

#include <cmath>

#include "clogbox/simulation.h"
#include "silo_world.h"
#include "test_helpers.h"

using namespace clogbox;

namespace {

int count_fixtures(const b2Body* body, b2Shape::Type type) {
  int n = 0;
  for (const b2Fixture* f = body->GetFixtureList(); f; f = f->GetNext()) n += f->GetType() == type;
  return n;
}

// Steps a simulation until it leaves kSettling (or a final phase), returning it settled.
void settle(Simulation& sim) {
  sim.fill();
  while (sim.phase() == Phase::kSettling || sim.phase() == Phase::kTapping) sim.step();
}

}  // namespace

TEST(Knobs, BoxWallsArePolygonFixturesWithTheSameInnerFaces) {
  Config edge = small_silo(Shape::kSquare, 3), box = edge;
  box.walls = WallModel::kBox;
  SiloWorld e(edge, edge.height), b(box, box.height);
  EXPECT_EQ(count_fixtures(e.box(), b2Shape::e_edge), 3);
  EXPECT_EQ(count_fixtures(e.box(), b2Shape::e_polygon), 0);
  EXPECT_EQ(count_fixtures(b.box(), b2Shape::e_polygon), 3);
  EXPECT_EQ(count_fixtures(b.box(), b2Shape::e_edge), 0);
  e.open_aperture();
  b.open_aperture();
  EXPECT_EQ(count_fixtures(b.box(), b2Shape::e_polygon), 4);  // two walls, two base pieces
  EXPECT_EQ(count_fixtures(b.box(), b2Shape::e_edge), 0);
  const auto se = e.wall_segments(), sb = b.wall_segments();
  ASSERT_EQ(se.size(), sb.size());
  for (size_t i = 0; i < se.size(); ++i) {
    EXPECT_FLOAT_EQ(se[i].x, sb[i].x);
    EXPECT_FLOAT_EQ(se[i].y, sb[i].y);
  }
  // The aperture's edges are the boxes' corners: a point just inside the aperture is outside
  // every box, a point just beside it is inside one.
  const float xc = float(box.width / 2), half = float(box.aperture / 2);
  auto inside_any = [&](b2Vec2 p) {
    for (const b2Fixture* f = b.box()->GetFixtureList(); f; f = f->GetNext())
      if (f->TestPoint(p)) return true;
    return false;
  };
  EXPECT_FALSE(inside_any({xc + half - 0.05f, -0.5f}));
  EXPECT_TRUE(inside_any({xc + half + 0.05f, -0.5f}));
  EXPECT_TRUE(inside_any({-0.5f, 5.0f}));  // the left wall's box
}

TEST(Knobs, BoxWallsHoldTheGrainsAndClog) {
  Config c = small_silo(Shape::kSquare, 1.6);
  c.walls = WallModel::kBox;
  const RunResult r = run_avalanche(c, 11);
  EXPECT_EQ(r.outcome, Outcome::kClogged);
  EXPECT_EQ(r.s + r.remaining, c.grains);
  EXPECT_GE(r.arch.grains.size(), 2u);
}

TEST(Knobs, SolverSwitchesReachBox2D) {
  Config c = small_silo(Shape::kDisk, 3);
  SiloWorld on(c, c.height);
  EXPECT_TRUE(on.world().GetAllowSleeping());
  EXPECT_TRUE(on.world().GetWarmStarting());
  EXPECT_TRUE(on.world().GetContinuousPhysics());
  c.sleep = c.warm_starting = c.continuous = false;
  SiloWorld off(c, c.height);
  EXPECT_FALSE(off.world().GetAllowSleeping());
  EXPECT_FALSE(off.world().GetWarmStarting());
  EXPECT_FALSE(off.world().GetContinuousPhysics());
}

TEST(Knobs, RestitutionThresholdIsInUnitsOfSqrtGd) {
  Config c = small_silo(Shape::kPentagon, 3);
  SiloWorld stock(c, c.height);
  const b2Body* g = stock.add_grain(0, 5, 5, 0);
  EXPECT_FLOAT_EQ(g->GetFixtureList()->GetRestitutionThreshold(), 1.0f);  // Box2D's 1 d/s
  EXPECT_FLOAT_EQ(stock.box()->GetFixtureList()->GetRestitutionThreshold(), 1.0f);
  c.restitution_threshold = 0.5;
  SiloWorld scaled(c, c.height);
  const b2Body* h = scaled.add_grain(0, 5, 5, 0);
  const float want = float(0.5 * std::sqrt(c.gravity / c.grain_size));  // 0.5 sqrt(g d) in d/s
  EXPECT_FLOAT_EQ(h->GetFixtureList()->GetRestitutionThreshold(), want);
  EXPECT_FLOAT_EQ(scaled.box()->GetFixtureList()->GetRestitutionThreshold(), want);
}

TEST(Knobs, WithSleepingOffNothingSleepsAndTheWindowRunsToItsEnd) {
  Config c = small_silo(Shape::kSquare, 1.6);
  int asleep_runs = 0;
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    const RunResult on = run_avalanche(c, seed);
    asleep_runs += on.window_ended_asleep;
  }
  EXPECT_GT(asleep_runs, 0) << "the reference runs never slept: the test would prove nothing";
  c.sleep = false;
  for (uint64_t seed = 1; seed <= 2; ++seed) {
    const RunResult off = run_avalanche(c, seed);
    EXPECT_FALSE(off.window_ended_asleep);
    EXPECT_EQ(off.awake_grains, off.remaining) << "a grain slept with sleeping off";
  }
}

TEST(Knobs, EachSettleRuleStopsWhereItSays) {
  Config c = small_silo(Shape::kHexagon, 3);
  const double unit = std::sqrt(c.gravity_units());
  int64_t speed_steps = 0, energy_steps = 0;
  for (SettleRule rule : {SettleRule::kSpeed, SettleRule::kEnergy, SettleRule::kAsleep}) {
    c.settle_rule = rule;
    Simulation sim(c, 5);
    settle(sim);
    ASSERT_EQ(sim.phase(), Phase::kSettled) << settle_rule_name(rule);
    const Frame f = sim.frame();
    double max_v = 0, sum_v2 = 0;
    for (const GrainState& g : f.grains) {
      max_v = std::max(max_v, double(g.speed));
      sum_v2 += double(g.speed) * g.speed;
    }
    const double limit = c.settle_speed * unit;
    const int64_t steps = sim.packing().settle_steps;
    if (rule == SettleRule::kSpeed) {
      EXPECT_LT(max_v, limit);  // linear speed alone is below the rim-speed bound
      speed_steps = steps;
    } else if (rule == SettleRule::kEnergy) {
      EXPECT_LT(std::sqrt(sum_v2 / f.grains.size()), limit);
      energy_steps = steps;
    } else {
      EXPECT_EQ(max_v, 0.0) << "Box2D zeroes a sleeping body's velocity";
    }
  }
  // rms(v^2 + k^2 w^2) <= max(|v| + R|w|): the energy rule holds whenever the speed rule does.
  EXPECT_LE(energy_steps, speed_steps);
}

TEST(Knobs, AsleepRuleNeedsSleeping) {
  Config c = small_silo(Shape::kDisk, 3);
  c.settle_rule = SettleRule::kAsleep;
  c.sleep = false;
  const auto errors = validate(c);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].field, "settle-rule");
}

TEST(Knobs, ColumnFillStartsHigherAndLayersArriveOneAfterAnother) {
  Config box = small_silo(Shape::kTriangle, 3);
  box.height = 60;  // room for every grain in the box itself
  Config column = box, layers = box;
  column.fill = FillMode::kColumn;
  layers.fill = FillMode::kLayers;
  Simulation b(box, 9), col(column, 9), lay(layers, 9);
  b.fill();
  col.fill();
  lay.fill();
  // Walls reach 1 d over the highest grain top, and at least the fill's own top.
  EXPECT_LE(b.frame().wall_top, box.height + 2);
  EXPECT_GE(col.frame().wall_top, 2 * column.height);
  double top_box = 0, top_col = 0;
  for (const GrainState& g : b.frame().grains) top_box = std::max(top_box, double(g.y));
  for (const GrainState& g : col.frame().grains) top_col = std::max(top_col, double(g.y));
  EXPECT_GT(top_col, top_box + 0.5 * box.height);
  EXPECT_EQ(int(b.frame().grains.size()), box.grains);
  const size_t first_layer = lay.frame().grains.size();
  EXPECT_LT(first_layer, size_t(layers.grains)) << "the layered fill dropped everything at once";
  for (const GrainState& g : lay.frame().grains) EXPECT_LT(g.y, 10.5);  // the first band
  size_t seen = first_layer;
  int drops = 0;
  while (lay.phase() == Phase::kSettling) {
    lay.step();
    const size_t now = lay.frame().grains.size();
    if (now > seen) ++drops, seen = now;
  }
  EXPECT_EQ(lay.phase(), Phase::kSettled);
  EXPECT_EQ(int(seen), layers.grains);
  EXPECT_GE(drops, 1);
  EXPECT_EQ(lay.in_silo(), layers.grains);
}

TEST(Knobs, DefaultsAreWhatClogboxAlwaysDid) {
  const Config c;
  EXPECT_EQ(c.walls, WallModel::kEdge);
  EXPECT_TRUE(c.sleep);
  EXPECT_EQ(c.settle_rule, SettleRule::kSpeed);
  EXPECT_EQ(c.fill, FillMode::kBox);
  EXPECT_TRUE(c.warm_starting);
  EXPECT_TRUE(c.continuous);
  EXPECT_DOUBLE_EQ(c.restitution_threshold_units(), 1.0);
}

TEST(Knobs, PolygonSkinRoundsGrainsAndWallsAlike) {
  Config c = small_silo(Shape::kHeptagon, 3);
  SiloWorld stock(c, c.height);
  EXPECT_EQ(stock.grain_shape().box2d_shapes().front()->m_radius,
            b2_polygonRadius);  // Box2D's own, bit for bit
  c.polygon_skin = 0.1;
  SiloWorld thick(c, c.height);
  EXPECT_FLOAT_EQ(thick.grain_shape().box2d_shapes().front()->m_radius, 0.1f);
  for (const b2Fixture* f = thick.box()->GetFixtureList(); f; f = f->GetNext())
    EXPECT_FLOAT_EQ(f->GetShape()->m_radius, 0.1f);
  // Two heptagons touch 2 skins apart: a grain resting on the base sits a skin higher.
  c.grains = 1;
  Simulation sim(c, 3);
  sim.fill();
  while (sim.phase() == Phase::kSettling) sim.step();
  const GrainState g = sim.frame().grains.at(0);
  const double inradius = make_grain_geometry(c.shape, c.criterion).inradius;
  const double circumradius = make_grain_geometry(c.shape, c.criterion).circumradius;
  EXPECT_GT(g.y, inradius + 0.1 + 0.1 - 0.02);  // its own skin and the base's
  EXPECT_LT(g.y, circumradius + 0.2 + 0.02);
}
