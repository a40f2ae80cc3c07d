// The tap protocol: the pulse, the packing fraction, and what tapping does to a loose pile.
#include <gtest/gtest.h>

#include <cmath>

#include "clogbox/simulation.h"
#include "tap_pulse.h"
#include "test_helpers.h"

using namespace clogbox;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

TEST(Tap, PulseHasTheRequestedPeakAcceleration) {
  Config c;
  c.tap_intensity = 3;
  c.tap_duration = 0.04;
  const TapPulse pulse(c);
  // z = Z sin(pi t / T): peak acceleration Z (pi/T)^2 = 3 g.
  EXPECT_NEAR(pulse.amplitude() * (kPi / c.tap_duration) * (kPi / c.tap_duration),
              3 * c.gravity_units(), 1e-9);
  double z = 0;
  for (int64_t k = 0; k < pulse.steps(); ++k) {
    z += pulse.velocity_at_step(k) * c.dt();
    EXPECT_NEAR(z, pulse.displacement(std::min(double(k + 1) * c.dt(), c.tap_duration)), 1e-9);
  }
  EXPECT_NEAR(z, 0, 1e-9);
}

TEST(Tap, TheBaseMovesByTheRequestedPulse) {
  Config c = small_silo(Shape::kDisk, 2.0);
  c.protocol = Protocol::kTap;
  c.taps = 1;
  c.tap_intensity = 2;
  const TapPulse pulse(c);
  Simulation sim(c, 1);
  sim.fill();
  while (sim.phase() == Phase::kSettling) sim.step();
  ASSERT_EQ(sim.phase(), Phase::kTapping);
  double peak = 0;
  for (int64_t k = 0; sim.phase() == Phase::kTapping; ++k) {
    sim.step();
    const double z = sim.frame().base_offset;
    if (sim.phase() == Phase::kTapping) {
      EXPECT_NEAR(z, pulse.displacement(double(k + 1) * c.dt()), 2e-4) << "step " << k;
    }
    peak = std::max(peak, z);
  }
  EXPECT_NEAR(peak, pulse.amplitude(), 0.01 * pulse.amplitude());
  EXPECT_EQ(sim.frame().base_offset, 0.0) << "the box returns exactly to its place";
  EXPECT_EQ(sim.taps_done(), 1);
  sim.advance(1 << 30);
  EXPECT_EQ(sim.phase(), Phase::kSettled);
}

TEST(Tap, PackingFractionOfHandBuiltLattices) {
  const GrainGeometry disk = make_grain_geometry(Shape::kDisk, SizeCriterion::kArea);
  std::vector<Vec2> square, hexagonal;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 60; ++j) square.push_back({0.5 + i, 0.5 + j});
  const double h = std::sqrt(3.0) / 2;
  for (int j = 0; j < 70; ++j)
    for (int i = 0; i < 40; ++i) hexagonal.push_back({0.5 + i + (j % 2) * 0.5, 0.5 + j * h});
  EXPECT_NEAR(measure_packing_fraction(square, disk, 40), kPi / 4, 0.02 * kPi / 4);
  EXPECT_NEAR(measure_packing_fraction(hexagonal, disk, 40.5), kPi / (2 * std::sqrt(3.0)),
              0.02 * kPi / (2 * std::sqrt(3.0)));
  EXPECT_EQ(measure_packing_fraction({{1, 1}, {2, 2}}, disk, 40), 0.0) << "too few grains";
}

TEST(Tap, TappingALoosePileCompactsIt) {
  Config c = small_silo(Shape::kPentagon, 2.0);
  c.grains = 300;
  c.width = 14;
  c.height = 40;
  c.friction = 0.9;  // frictional pentagons pile loosely
  c.protocol = Protocol::kTap;
  c.taps = 6;
  c.tap_intensity = 1.5;
  const Packing p = settle_packing(c, 3);
  ASSERT_TRUE(p.settled);
  EXPECT_GT(p.packing_fraction_before_tap, 0.5);
  EXPECT_GT(p.packing_fraction, p.packing_fraction_before_tap)
      << "before " << p.packing_fraction_before_tap << " after " << p.packing_fraction;
}

TEST(Tap, SameSeedSameTappedPackingBitForBit) {
  Config c = small_silo(Shape::kSquare, 2.0);
  c.protocol = Protocol::kTap;
  c.taps = 2;
  const Packing a = settle_packing(c, 4), b = settle_packing(c, 4);
  ASSERT_EQ(a.bodies.size(), b.bodies.size());
  for (size_t i = 0; i < a.bodies.size(); ++i) {
    EXPECT_EQ(a.bodies[i].x, b.bodies[i].x);
    EXPECT_EQ(a.bodies[i].y, b.bodies[i].y);
    EXPECT_EQ(a.bodies[i].angle, b.bodies[i].angle);
  }
  EXPECT_EQ(run_avalanche(c, 4).state_hash, run_avalanche(c, 4).state_hash);
}
