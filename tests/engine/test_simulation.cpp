// Physics a researcher relies on, on small silos: grains are conserved, never cross a wall, a
// narrow aperture clogs under a real arch, a wide one discharges.
#include <gtest/gtest.h>

#include <cmath>

#include "clogbox/simulation.h"
#include "test_helpers.h"
#include "watch_avalanche.h"

using namespace clogbox;

TEST(Simulation, PhasesOfOneAvalanche) {
  Simulation sim(small_silo(Shape::kDisk, 2.0), 1);
  EXPECT_EQ(sim.phase(), Phase::kEmpty);
  sim.fill();
  EXPECT_EQ(sim.phase(), Phase::kSettling);
  EXPECT_EQ(sim.in_silo(), 150);
  sim.advance(1000000);
  EXPECT_EQ(sim.phase(), Phase::kSettled);
  EXPECT_GT(sim.time(), sim.config().settle_min_time);
  sim.open_aperture();
  EXPECT_EQ(sim.phase(), Phase::kDischarging);
  EXPECT_TRUE(sim.frame().aperture_open);
  sim.advance(10000000);
  EXPECT_TRUE(phase_is_final(sim.phase()));
}

TEST(Simulation, ConservesGrainsAndRespectsWalls) {
  for (Shape s : {Shape::kDisk, Shape::kSquare, Shape::kTriangle}) {
    Simulation sim(small_silo(s, 3.0), 4);
    sim.fill();
    WatchAvalanche().run(sim);
    EXPECT_TRUE(phase_is_final(sim.phase())) << shape_name(s);
    const RunResult& r = sim.result();
    EXPECT_EQ(r.s + r.remaining, 150) << shape_name(s);
  }
}

TEST(Simulation, NarrowApertureClogsUnderAnArchSpanningIt) {
  for (Shape s : {Shape::kDisk, Shape::kSquare, Shape::kPentagon}) {
    const Config c = small_silo(s, 1.6);
    Simulation sim(c, 2);
    sim.fill();
    sim.advance(1 << 30);
    sim.open_aperture();
    sim.advance(1 << 30);
    ASSERT_EQ(sim.phase(), Phase::kClogged) << shape_name(s);
    const RunResult& r = sim.result();
    EXPECT_EQ(r.outcome, Outcome::kClogged);
    EXPECT_FALSE(r.censored);
    ASSERT_GE(r.arch.path.size(), 2u) << shape_name(s);
    ASSERT_FALSE(r.arch.grains.empty());
    const Frame f = sim.frame();
    auto grain = [&](int id) -> const GrainState& {
      for (const GrainState& g : f.grains)
        if (g.id == id) return g;
      throw std::runtime_error("arch grain not in the frame");
    };
    const double R = f.geometry.circumradius, xc = c.width / 2, half = c.aperture / 2;
    // The path's ends rest on the base, one left of the aperture, one right of it.
    const GrainState& first = grain(r.arch.path.front());
    const GrainState& last = grain(r.arch.path.back());
    EXPECT_LT(first.y, R + 0.05) << shape_name(s) << ": left end not on the base";
    EXPECT_LT(last.y, R + 0.05) << shape_name(s) << ": right end not on the base";
    EXPECT_LT(first.x, xc - half + R) << shape_name(s);
    EXPECT_GT(last.x, xc + half - R) << shape_name(s);
    // The arch proper covers the aperture's centre and is flagged in the frame.
    double lo = 1e9, hi = -1e9;
    for (int id : r.arch.grains) {
      lo = std::min(lo, grain(id).x);
      hi = std::max(hi, grain(id).x);
      EXPECT_TRUE(grain(id).in_arch);
    }
    EXPECT_LT(lo, xc);
    EXPECT_GT(hi, xc);
    EXPECT_NEAR(r.arch.span, hi - lo, 1e-9);
    EXPECT_EQ(f.arch, r.arch.grains);
    // No grain passed during the last clog_timeout seconds of the run.
    EXPECT_GE(r.duration_s - r.flow_time_s, c.clog_timeout - 1e-9);
  }
}

TEST(Simulation, WideApertureDischargesAsCensored) {
  const Config c = small_silo(Shape::kDisk, 6.0);
  const RunResult r = run_avalanche(c, 3);
  EXPECT_EQ(r.outcome, Outcome::kDischarged);
  EXPECT_TRUE(r.censored);
  EXPECT_GE(r.s, c.grains - r.remaining);
  EXPECT_GT(r.s, c.grains / 2);
  EXPECT_TRUE(r.arch.grains.empty());
  EXPECT_GT(r.flow_rate, 0);
}

TEST(Simulation, SettlingCapRecordsUnsettled) {
  Config c = small_silo(Shape::kDisk, 3.0);
  c.settle_min_time = 0;
  c.settle_max_time = 0.02;  // grains are still falling
  const RunResult r = run_avalanche(c, 1);
  EXPECT_EQ(r.outcome, Outcome::kUnsettled);
  EXPECT_EQ(r.s, 0);
  EXPECT_FALSE(r.packing_info.settled);
}

TEST(Simulation, SeedsDependOnShapeAndRunNotAperture) {
  EXPECT_NE(derive_run_seed(1, Shape::kDisk, 0), derive_run_seed(1, Shape::kDisk, 1));
  EXPECT_NE(derive_run_seed(1, Shape::kDisk, 0), derive_run_seed(1, Shape::kSquare, 0));
  EXPECT_NE(derive_run_seed(1, Shape::kDisk, 0), derive_run_seed(2, Shape::kDisk, 0));
  EXPECT_EQ(derive_run_seed(9, Shape::kHexagon, 42), derive_run_seed(9, Shape::kHexagon, 42));
}
