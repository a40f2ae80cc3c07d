// One seed, one avalanche, bit for bit: as Box2D's own determinism test hashes transforms after a
// fixed scene, we hash the final grain transforms and the end step of whole avalanches.
#include <gtest/gtest.h>

#include <thread>

#include "clogbox/memory.h"
#include "clogbox/simulation.h"
#include "test_helpers.h"

using namespace clogbox;

TEST(Determinism, SameSeedSameAvalancheBitForBit) {
  const Config c = small_silo(Shape::kSquare, 2.5);
  const RunResult a = run_avalanche(c, 77), b = run_avalanche(c, 77);
  EXPECT_EQ(a.s, b.s);
  EXPECT_EQ(a.state_hash, b.state_hash);
  EXPECT_EQ(a.discharge_steps, b.discharge_steps);
  const RunResult other = run_avalanche(c, 78);
  EXPECT_NE(a.state_hash, other.state_hash);
}

// The allocator policy (clogbox/memory.h) only decides when freed memory goes back to the kernel:
// with glibc's default thresholds and with the engine's, the same avalanche, bit for bit.
TEST(Determinism, AllocatorPolicyChangesNoAvalanche) {
  Config c = small_silo(Shape::kSquare, 2.5);
  c.grains = 300;  // enough contacts for Box2D's solver arrays to outgrow its 100 KB stack
  c.height = 40;
  use_retaining_allocator(false);
  const RunResult with_default = run_avalanche(c, 21);
  use_retaining_allocator(true);
  const RunResult retaining = run_avalanche(c, 21);
  EXPECT_EQ(with_default.state_hash, retaining.state_hash);
  EXPECT_EQ(with_default.s, retaining.s);
  EXPECT_EQ(with_default.discharge_steps, retaining.discharge_steps);
}

TEST(Determinism, ReusedPackingGivesTheFreshAvalanche) {
  Config c = small_silo(Shape::kDisk, 2.5);
  const Packing p = settle_packing(c, 5);
  const RunResult fresh = run_avalanche(c, 5);
  const RunResult reused = discharge_packing(c, p, 5);
  EXPECT_EQ(fresh.state_hash, reused.state_hash);
  EXPECT_EQ(fresh.s, reused.s);
  // The same packing through another aperture is a different avalanche of the same fill.
  c.aperture = 4.0;
  const RunResult wider = discharge_packing(c, p, 5);
  EXPECT_EQ(wider.packing_info.fill_height, fresh.packing_info.fill_height);
  EXPECT_NE(wider.state_hash, fresh.state_hash);
}

TEST(Determinism, SteppedSimulationEqualsOneCallRun) {
  const Config c = small_silo(Shape::kTriangle, 2.5);
  Simulation sim(c, 9);
  sim.fill();
  while (sim.phase() == Phase::kSettling) sim.step();
  sim.open_aperture();
  while (!phase_is_final(sim.phase())) sim.step();
  EXPECT_EQ(sim.result().state_hash, run_avalanche(c, 9).state_hash);
}

TEST(Determinism, IndependentOfOtherThreads) {
  const Config c = small_silo(Shape::kPentagon, 2.5);
  const uint64_t expected = run_avalanche(c, 3).state_hash;
  uint64_t h1 = 0, h2 = 0;
  std::thread t1([&] { h1 = run_avalanche(c, 3).state_hash; });
  std::thread t2([&] { h2 = run_avalanche(c, 3).state_hash; });
  t1.join();
  t2.join();
  EXPECT_EQ(h1, expected);
  EXPECT_EQ(h2, expected);
}
