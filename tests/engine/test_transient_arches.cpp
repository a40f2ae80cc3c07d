// Transient arches (docs/physics.md, "Transient arches"): a hand-built chain across the aperture
// that forms and breaks counts once; a run's count is the same when replayed step by step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "arch_watch.h"
#include "clogbox/simulation.h"
#include "silo_world.h"
#include "test_helpers.h"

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

// A real discharge: disks at D = 3.5 in the small silo form arches that break before the clog
// (seeds 1 and 3 count 1 and 2 on the reference machine). Stepped one check at a time, every
// arch the watch shows is a chain of touching grains above the base, centred over the opening, and
// each time one vanishes while the discharge goes on the count goes up by exactly one.
TEST(TransientArches, ARealDischargeCountsArchesThatSpanTheAperture) {
  int counted = 0;
  for (uint64_t seed : {1, 3}) {
    const Config c = small_silo(Shape::kDisk, 3.5);
    Simulation sim(c, seed);
    sim.fill();
    sim.advance(int64_t{1} << 40);
    sim.open_aperture();
    const double left = c.width / 2 - c.aperture / 2, right = c.width / 2 + c.aperture / 2;
    int vanished = 0;
    bool standing = false;
    while (!phase_is_final(sim.phase())) {
      sim.advance(kArchCheckSteps);
      if (sim.phase() != Phase::kDischarging) break;
      const Frame f = sim.frame();
      if (f.live_arch.empty()) {
        if (standing) ++vanished;
        standing = false;
        EXPECT_EQ(f.transient_arches, vanished) << seed << " at t = " << f.time;
        continue;
      }
      standing = true;
      std::map<int, const GrainState*> by_id;
      for (const GrainState& g : f.grains) by_id[g.id] = &g;
      std::vector<const GrainState*> chain;
      for (int id : f.live_arch) {
        ASSERT_TRUE(by_id.count(id)) << "arch grain " << id << " is not in the silo";
        chain.push_back(by_id.at(id));
      }
      // The trimming keeps the part of the left-to-right path that goes outwards from the grain
      // nearest the aperture's centre (docs/physics.md): that grain is over the opening.
      const auto centre = std::min_element(chain.begin(), chain.end(), [&](auto* a, auto* b) {
        return std::abs(a->x - c.width / 2) < std::abs(b->x - c.width / 2);
      });
      EXPECT_GE((*centre)->x, left) << seed << " at t = " << f.time;
      EXPECT_LE((*centre)->x, right) << seed << " at t = " << f.time;
      for (size_t i = 1; i < chain.size(); ++i) {
        const double gap = std::hypot(chain[i]->x - chain[i - 1]->x, chain[i]->y - chain[i - 1]->y);
        EXPECT_LT(gap, 1.05) << "neighbours in the arch do not touch (disks of diameter 1)";
      }
      for (const GrainState* g : chain) EXPECT_GT(g->y, 0) << "an arch grain below the base";
    }
    const RunResult once = run_avalanche(c, seed);
    EXPECT_EQ(sim.result().state_hash, once.state_hash) << seed;
    EXPECT_EQ(sim.result().transient_arches, once.transient_arches) << seed;
    EXPECT_EQ(sim.result().transient_arches, vanished) << seed;
    counted += once.transient_arches;
  }
  EXPECT_GT(counted, 0) << "no arch formed and broke: the test would show nothing";
}
