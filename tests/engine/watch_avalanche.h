// Steps an avalanche one step at a time and checks at every step what a physicist relies on:
// every grain is a body of the world or has passed, none twice, none through a wall or the base.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "clogbox/simulation.h"

namespace clogbox {

// Runs one avalanche step by step, checking conservation and walls at every step.
struct WatchAvalanche {
  int max_checked_steps = 200000;
  void run(Simulation& sim) {
    const Config& c = sim.config();
    const double R = make_grain_geometry(c.shape, c.criterion).circumradius;
    const double xc = c.width / 2, half = c.aperture / 2;
    const int n = c.grains;
    std::vector<char> was_passed(n, 0);
    for (int k = 0; k < max_checked_steps && !phase_is_final(sim.phase()); ++k) {
      if (sim.phase() == Phase::kSettled) sim.open_aperture();
      sim.step();
      ASSERT_EQ(sim.passed() + sim.in_silo(), n) << "grain count not conserved";
      const Frame f = sim.frame();
      // Counted from the bodies themselves, not from the counters (which move together): every
      // id at most once, the grains still in the silo are in_silo(), and a grain leaves the
      // world only after it has passed.
      std::vector<char> present(n, 0);
      int in_frame_unpassed = 0;
      for (const GrainState& g : f.grains) {
        ASSERT_GE(g.id, 0);
        ASSERT_LT(g.id, n);
        ASSERT_FALSE(present[g.id]) << "grain " << g.id << " duplicated";
        present[g.id] = 1;
        in_frame_unpassed += !g.passed;
      }
      ASSERT_EQ(in_frame_unpassed, sim.in_silo()) << "a body was lost or added";
      for (int id = 0; id < n; ++id)
        ASSERT_TRUE(present[id] || was_passed[id]) << "grain " << id << " vanished unpassed";
      for (const GrainState& g : f.grains) {
        // Centres stay between the walls (a grain's centre is at least its inradius inside).
        ASSERT_GT(g.x, 0.0) << "grain " << g.id << " through the left wall";
        ASSERT_LT(g.x, c.width) << "grain " << g.id << " through the right wall";
        if (!g.passed) {
          ASSERT_GT(g.y, -0.02) << "grain " << g.id << " below the base";
        }
        if (g.passed && !was_passed[g.id]) {  // just crossed the base: through the aperture
          was_passed[g.id] = 1;
          ASSERT_LT(std::abs(g.x - xc), half + R) << "grain " << g.id << " through the base";
          ASSERT_TRUE(f.aperture_open);
        }
      }
    }
  }
};

}  // namespace clogbox
