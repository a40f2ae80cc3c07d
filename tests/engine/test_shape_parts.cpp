// Grain shapes as parts: a shape unknown to the engine (a domino, a 2:1 rectangle built from two
// square fixtures) is defined in this file and registered, and the whole engine takes it: names,
// validation, fill, Box2D bodies, contacts, an avalanche.
#include <box2d/box2d.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "clogbox/simulation.h"
#include "contact_graph.h"
#include "fill.h"
#include "shapes/grain_shape.h"
#include "silo_world.h"
#include "test_helpers.h"
#include "watch_avalanche.h"

using namespace clogbox;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr Shape kDomino = static_cast<Shape>(100);

// A 2a x a rectangle of the unit disk's area, as two a x a squares side by side.
class Domino final : public GrainShape {
 public:
  static GrainGeometry domino_geometry(double a) {
    GrainGeometry g;
    g.shape = kDomino;
    g.round = false;
    g.circumradius = a * std::sqrt(5.0) / 2;
    g.inradius = a / 2;
    g.min_width = a;
    g.area = 2 * a * a;
    g.perimeter = 6 * a;
    g.local_vertices = {{-a, -a / 2}, {a, -a / 2}, {a, a / 2}, {-a, a / 2}};
    return g;
  }
  Domino(float skin) : GrainShape(domino_geometry(std::sqrt(kPi / 8))) {
    const float h = static_cast<float>(geometry().inradius);
    left_.SetAsBox(h, h, b2Vec2(-h, 0), 0);
    right_.SetAsBox(h, h, b2Vec2(h, 0), 0);
    left_.m_radius = right_.m_radius = skin;
    set_box2d_shapes({&left_, &right_});
  }
  double skin() const override { return left_.m_radius; }

 private:
  b2PolygonShape left_, right_;
};

void register_domino_once() {
  static const bool registered = [] {
    register_shape({kDomino, "domino",
                    [](SizeCriterion, float skin) { return std::make_unique<Domino>(skin); }});
    return true;
  }();
  (void)registered;
}

Config domino_silo(double aperture) {
  register_domino_once();
  return small_silo(kDomino, aperture);
}

}  // namespace

TEST(ShapeParts, TheRegistryRefusesATakenIdOrNameAndUnknownIds) {
  auto square = [](SizeCriterion c, float skin) {
    return make_grain_shape(Shape::kSquare, c, skin);
  };
  EXPECT_THROW(register_shape({Shape::kSquare, "block", square}), std::invalid_argument);
  EXPECT_THROW(register_shape({static_cast<Shape>(101), "square", square}), std::invalid_argument);
  EXPECT_THROW(register_shape({static_cast<Shape>(102), "", square}), std::invalid_argument);
  EXPECT_THROW(make_grain_shape(static_cast<Shape>(103), SizeCriterion::kArea, 0.01f),
               std::invalid_argument);
  EXPECT_EQ(shape_name(static_cast<Shape>(103)), "unknown");
  Config c = small_silo(static_cast<Shape>(103), 3);
  const auto errors = validate(c);
  ASSERT_FALSE(errors.empty());
  EXPECT_EQ(errors.front().field, "shape");
}

TEST(ShapeParts, ARegisteredShapeIsKnownByNameAndValidates) {
  const Config c = domino_silo(4);
  EXPECT_EQ(parse_shape("domino"), kDomino);
  EXPECT_EQ(shape_name(kDomino), "domino");
  EXPECT_NE(shape_names_joined().find("domino"), std::string::npos);
  EXPECT_TRUE(validate(c).empty());
  const GrainGeometry g = make_grain_geometry(kDomino, SizeCriterion::kArea);
  EXPECT_NEAR(g.area, kPi / 4, 1e-12);  // equal area with the disk
  // Narrower than the domino's short side nothing passes: the validation reads min_width.
  Config narrow = c;
  narrow.aperture = 0.9 * g.min_width;
  ASSERT_FALSE(validate(narrow).empty());
  EXPECT_EQ(validate(narrow).front().field, "aperture");
}

TEST(ShapeParts, ItsGrainsAreBodiesOfItsFixturesFilledWithoutOverlap) {
  const Config c = domino_silo(4);
  SiloWorld silo(c, c.height);
  const FillResult f = random_fill(c, silo.grain_shape(), 5);
  ASSERT_EQ(int(f.grains.size()), c.grains);
  std::vector<b2Body*> bodies;
  for (size_t i = 0; i < f.grains.size(); ++i)
    bodies.push_back(silo.add_grain(int(i), f.grains[i].x, f.grains[i].y, f.grains[i].angle));
  for (b2Body* b : bodies) {
    int fixtures = 0;
    for (b2Fixture* x = b->GetFixtureList(); x; x = x->GetNext()) ++fixtures;
    ASSERT_EQ(fixtures, 2);
  }
  // No fixture of one grain overlaps any fixture of another (every pair, not the fill's test).
  for (size_t i = 0; i < bodies.size(); ++i)
    for (size_t j = i + 1; j < bodies.size(); ++j)
      for (b2Fixture* p = bodies[i]->GetFixtureList(); p; p = p->GetNext())
        for (b2Fixture* q = bodies[j]->GetFixtureList(); q; q = q->GetNext())
          ASSERT_FALSE(b2TestOverlap(p->GetShape(), 0, q->GetShape(), 0, bodies[i]->GetTransform(),
                                     bodies[j]->GetTransform()))
              << "grains " << i << " and " << j << " overlap";
}

TEST(ShapeParts, ANeighbourTouchingWithBothFixturesIsOneContact) {
  const Config c = domino_silo(4);
  SiloWorld silo(c, c.height);
  const double a = 2 * silo.geometry().inradius, skin = silo.grain_shape().skin();
  // Flat on the base, and a second one lying on the first: each pair of bodies touches with two
  // fixture contacts (two squares on two squares, two squares on the base).
  silo.add_grain(0, 5, float(a / 2 + skin), 0);
  silo.add_grain(1, 5, float(1.5 * a + 3 * skin), 0);
  for (int k = 0; k < 3; ++k) silo.step();
  int raw = 0;
  for (b2Contact* ct = silo.world().GetContactList(); ct; ct = ct->GetNext())
    raw += ct->IsTouching();
  ASSERT_GE(raw, 4);  // Box2D's own contacts: at least two per touching pair
  const std::vector<int> counts = contact_counts(silo, 2);
  EXPECT_EQ(counts[0], 2);  // the base and the upper domino
  EXPECT_EQ(counts[1], 1);  // the lower domino
}

TEST(ShapeParts, AnAvalancheOfItConservesGrainsAndRepeatsBitForBit) {
  const Config c = domino_silo(4);
  Simulation sim(c, 9);
  sim.fill();
  WatchAvalanche().run(sim);  // every step: each grain a body or passed, none through a wall
  ASSERT_TRUE(phase_is_final(sim.phase()));
  const RunResult r = sim.result();
  EXPECT_EQ(r.s + r.remaining, c.grains);
  EXPECT_GT(r.s, 0);
  EXPECT_EQ(run_avalanche(c, 9).state_hash, r.state_hash);
  // Its own seeds: the id is mixed in, so a domino run is not a square run's packing.
  EXPECT_NE(derive_run_seed(1, kDomino, 0), derive_run_seed(1, Shape::kSquare, 0));
}
