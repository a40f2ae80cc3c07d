// The unclog protocol (docs/physics.md, "Other protocols"): line of sight, reinjection, sequences.
#include <gtest/gtest.h>

#include "clogbox/simulation.h"
#include "line_of_sight.h"
#include "silo_world.h"
#include "test_helpers.h"

using namespace clogbox;

TEST(Unclog, LineOfSightOnAHandBuiltConfiguration) {
  Config c = small_silo(Shape::kDisk, 2.0);  // aperture centre at (5, 0)
  c.protocol = Protocol::kUnclog;
  SiloWorld silo(c, c.height);
  silo.open_aperture();
  // 0 right above the centre: sees it. 1 above 0: hidden by 0. 2 low on the left: sees it.
  // 3 at (8, 3) looks down the diagonal through 4 at (6.5, 1.5): hidden; 4 sees past 0
  // (0's centre is 0.71 d from 4's sight line, more than its radius). 5 is ignored (passed), so
  // it neither sees nor hides 6 behind it.
  const float pos[][2] = {{5, 1}, {5, 3}, {2, 0.6f}, {8, 3}, {6.5f, 1.5f}, {3.5f, 1.5f}, {2, 3}};
  std::vector<b2Body*> bodies;
  for (int i = 0; i < 7; ++i) bodies.push_back(silo.add_grain(i, pos[i][0], pos[i][1], 0));
  std::vector<char> ignore(7, 0);
  ignore[5] = 1;
  EXPECT_EQ(line_of_sight_grains(silo, bodies, ignore), (std::vector<int>{0, 2, 4, 6}));
  ignore[5] = 0;  // now 5 stands between 6 and the aperture
  EXPECT_EQ(line_of_sight_grains(silo, bodies, ignore), (std::vector<int>{0, 2, 4, 5}));
}

TEST(Unclog, KeepsNGrainsAndRestartsAfterEachClog) {
  Config c = small_silo(Shape::kDisk, 1.8);
  c.protocol = Protocol::kUnclog;
  c.avalanches = 3;
  Simulation sim(c, 4);
  sim.fill();
  sim.advance(1 << 30);
  ASSERT_EQ(sim.phase(), Phase::kSettled);
  sim.open_aperture();
  int clogs = 0;
  for (int guard = 0; guard < 20 && !sim.sequence_done(); ++guard) {
    while (!phase_is_final(sim.phase())) {
      sim.step();
      ASSERT_EQ(int(sim.frame().grains.size()), c.grains) << "reinjection lost or made a grain";
    }
    if (sim.phase() != Phase::kClogged) break;
    ++clogs;
    const std::vector<int> sight = sim.line_of_sight();
    ASSERT_FALSE(sight.empty());
    const Frame f = sim.frame();
    int flagged = 0;
    for (const GrainState& g : f.grains) flagged += g.line_of_sight;
    if (!sim.sequence_done()) {
      EXPECT_EQ(flagged, int(sight.size()));
    }
    sim.perturb();
  }
  const auto& results = sim.results();
  ASSERT_EQ(int(results.size()), 3);
  EXPECT_EQ(clogs, 3);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(results[i].avalanche, i);
    EXPECT_EQ(results[i].first_of_fill, i == 0);
    EXPECT_EQ(results[i].outcome, Outcome::kClogged);
    if (i > 0) {
      EXPECT_GE(results[i].perturbation_tries, 1);
      EXPECT_GT(results[i].s, 0) << "an avalanche after a perturbation moved grains";
    }
  }
}

TEST(Unclog, SequenceIsDeterministicAndCensorsEndlessFlow) {
  Config c = small_silo(Shape::kSquare, 2.0);
  c.protocol = Protocol::kUnclog;
  c.avalanches = 3;
  const Packing p = settle_packing(c, 8);
  const auto a = discharge_sequence(c, p, 8), b = discharge_sequence(c, p, 8);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].s, b[i].s);
    EXPECT_EQ(a[i].state_hash, b[i].state_hash);
  }
  c.shape = Shape::kDisk;
  c.aperture = 6.0;  // does not clog with reinjection: censored at N grains, sequence over
  const auto wide = discharge_sequence(c, settle_packing(c, 8), 8);
  ASSERT_EQ(wide.size(), 1u);
  EXPECT_TRUE(wide[0].censored);
  EXPECT_GE(wide[0].s, c.grains);
}
