// Transient arches (docs/physics.md, "Transient arches"): a hand-built chain across the aperture
// that forms and breaks counts once; a run's count is the same when replayed step by step.
#include <gtest/gtest.h>

#include "arch_watch.h"
#include "clogbox/simulation.h"
#include "silo_world.h"
#include "small_silo.h"

using namespace clogbox;

namespace {

// A row of four disks resting on the base, overlapping by 0.05 d: the first on the base left of
// a 2 d aperture (x 4 to 6), the last on the base right of it, two over the gap.
struct Chain {
  Config config = small_silo(Shape::kDisk, 2.0);
  SiloWorld silo{config, config.height};
  std::vector<b2Body*> bodies;
  std::vector<char> passed;
  Chain() {
    silo.open_aperture();
    const float xs[] = {3.6f, 4.55f, 5.5f, 6.45f};
    for (int i = 0; i < 4; ++i) bodies.push_back(silo.add_grain(i, xs[i], 0.5f, 0));
    passed.assign(bodies.size(), 0);
    silo.step();  // Box2D finds the contacts in a step
  }
  void move(int id, float x, float y) {
    bodies[id]->SetTransform({x, y}, 0);
    silo.step();
  }
};

}  // namespace

TEST(TransientArches, AChainThatFormsAndBreaksCountsOnce) {
  Chain c;
  ArchWatch watch;
  watch.check(c.silo, c.bodies, c.passed);
  EXPECT_EQ(watch.arch(), (std::vector<int>{0, 1, 2, 3}));  // spanning: an arch, still standing
  EXPECT_EQ(watch.broken(), 0);
  watch.check(c.silo, c.bodies, c.passed);  // the same arch at the next check: not a new one
  EXPECT_EQ(watch.broken(), 0);
  c.move(2, 5.5f, 8.0f);  // the chain loses a grain: the arch broke
  watch.check(c.silo, c.bodies, c.passed);
  EXPECT_TRUE(watch.arch().empty());
  EXPECT_EQ(watch.broken(), 1);
  watch.check(c.silo, c.bodies, c.passed);  // still none: counted once
  EXPECT_EQ(watch.broken(), 1);
  c.move(2, 5.5f, 0.5f);  // it forms again and breaks again: a second one
  watch.check(c.silo, c.bodies, c.passed);
  EXPECT_FALSE(watch.arch().empty());
  c.move(1, 4.55f, 8.0f);
  watch.check(c.silo, c.bodies, c.passed);
  EXPECT_EQ(watch.broken(), 2);
  watch.reset();
  EXPECT_EQ(watch.broken(), 0);
}

TEST(TransientArches, AChainThatNeverSpansIsNoArch) {
  Chain c;
  c.move(3, 8.0f, 0.5f);  // the last grain far on the base right: nothing reaches it
  ArchWatch watch;
  watch.check(c.silo, c.bodies, c.passed);
  EXPECT_TRUE(watch.arch().empty());
  c.move(3, 9.0f, 0.5f);
  watch.check(c.silo, c.bodies, c.passed);
  EXPECT_EQ(watch.broken(), 0);
}

// The count is part of the avalanche: the one-call run and the stepped Simulation (the viewer's
// and the replay's path) agree, run for run, and some runs do see arches break.
TEST(TransientArches, ReplayReproducesTheCount) {
  for (uint64_t seed : {1, 2, 3}) {
    const Config c = small_silo(Shape::kSquare, 3.0);
    const RunResult once = run_avalanche(c, seed);
    Simulation sim(c, seed);
    sim.fill();
    sim.advance(int64_t{1} << 40);
    sim.open_aperture();
    int seen_live = 0;
    while (!phase_is_final(sim.phase())) {
      sim.advance(kArchCheckSteps);
      if (sim.phase() == Phase::kDischarging && !sim.frame().live_arch.empty()) ++seen_live;
      EXPECT_LE(sim.frame().transient_arches, once.transient_arches);
    }
    EXPECT_EQ(sim.result().state_hash, once.state_hash) << seed;
    EXPECT_EQ(sim.result().transient_arches, once.transient_arches) << seed;
    EXPECT_EQ(sim.transient_arches(), once.transient_arches) << seed;
    if (once.transient_arches > 0) {
      EXPECT_GT(seen_live, 0) << seed;
    }
  }
}
