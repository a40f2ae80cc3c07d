// The statistics the viewer shows after each avalanche, and the plots made of them.
#include <gtest/gtest.h>

#include "avalanche_log.h"
#include "stats_plots.h"

using namespace clogbox;
using namespace clogbox::viewer;

namespace {

RunResult clog(int s, int arch) {
  RunResult r;
  r.outcome = Outcome::kClogged;
  r.s = s;
  r.arch.grains.assign(arch, 0);
  return r;
}

RunResult discharged(int s) {
  RunResult r;
  r.outcome = Outcome::kDischarged;
  r.s = s;
  r.censored = true;
  return r;
}

}  // namespace

TEST(AvalancheLog, GroupsBy_ShapeAperture_AndPhysicsNotSeed) {
  Config a;
  a.shape = Shape::kSquare;
  a.aperture = 3;
  Config b = a;
  b.seed = 77;  // another sample of the same experiment
  Config c = a;
  c.aperture = 3.5;
  AvalancheLog log;
  log.record(a, clog(10, 4));
  log.record(b, clog(20, 5));
  log.record(c, clog(30, 6));
  EXPECT_EQ(log.group_count(), 2u);
  ASSERT_NE(log.group(a), nullptr);
  EXPECT_EQ(log.group(a), log.group(b));
  EXPECT_EQ(log.group(a)->runs, 2);
  EXPECT_EQ(log.group(a)->label, "square, D = 3");
  EXPECT_EQ(log.group(c)->runs, 1);
  EXPECT_EQ(log.total_runs(), 3);
  Config other = a;
  other.friction = 0.3;
  EXPECT_EQ(log.group(other), nullptr);
}

TEST(AvalancheLog, CountsAndJamming) {
  Config cfg;
  AvalancheLog log;
  log.record(cfg, clog(5, 3));
  log.record(cfg, clog(40, 4));
  log.record(cfg, discharged(150));
  RunResult unsettled;  // Outcome::kUnsettled by default
  log.record(cfg, unsettled);
  const GroupStats& g = *log.group(cfg);
  EXPECT_EQ(g.runs, 4);
  EXPECT_EQ(g.clogs, 2);
  EXPECT_EQ(g.censored, 1);
  EXPECT_EQ(g.unsettled, 1);
  EXPECT_EQ(g.samples.size(), 3u);  // unsettled runs are not avalanches
  EXPECT_DOUBLE_EQ(g.mean_arch, 3.5);
  EXPECT_EQ(g.last_s, 150);
  EXPECT_TRUE(g.last_censored);
  EXPECT_DOUBLE_EQ(g.mean_s, (5 + 40 + 150) / 3.0);
  // J_N for every N up to max s + 1, equal to the statistics module's.
  ASSERT_EQ(g.jamming.size(), 151u);
  for (const auto& p : g.jamming) {
    const Proportion expect = jamming_probability(g.samples, p.n);
    EXPECT_EQ(p.j.successes, expect.successes);
    EXPECT_EQ(p.j.trials, 3);
  }
  EXPECT_DOUBLE_EQ(g.jamming[5 - 1].j.value, 0.0);       // J_5: s < 5 never happened
  EXPECT_DOUBLE_EQ(g.jamming[6 - 1].j.value, 1.0 / 3);   // J_6: the s = 5 clog
  EXPECT_DOUBLE_EQ(g.jamming[41 - 1].j.value, 2.0 / 3);  // the censored one never clogs
  // The histogram holds the uncensored avalanches.
  int64_t in_bins = 0;
  for (const auto& b : g.histogram) in_bins += b.count;
  EXPECT_EQ(in_bins, 2);
}

TEST(StatsPlots, HistogramShowsNonEmptyBinsAndTheLatestAvalanche) {
  Config cfg;
  AvalancheLog log;
  for (int s : {1, 2, 2, 3, 8, 13, 40}) log.record(cfg, clog(s, 3));
  const GroupStats& g = *log.group(cfg);
  const render::Plot plot = histogram_plot(g);
  EXPECT_EQ(plot.x.scale, render::AxisScale::kLog);
  EXPECT_EQ(plot.y.scale, render::AxisScale::kLog);
  ASSERT_EQ(plot.series.size(), 2u);
  size_t non_empty = 0;
  for (const auto& b : g.histogram) non_empty += b.count > 0;
  EXPECT_EQ(plot.series[0].x.size(), non_empty);
  for (double y : plot.series[0].y) EXPECT_GT(y, 0);  // drawable on a log axis
  EXPECT_EQ(plot.series[1].x, (std::vector<double>{40, 40}));
  EXPECT_FALSE(plot.series[1].affects_range);
  EXPECT_NE(plot.annotations[0].find("7 avalanches"), std::string::npos);
}

TEST(StatsPlots, JammingCurveWithBandAndCurrentValue) {
  Config cfg;
  AvalancheLog log;
  for (int s : {3, 9, 27}) log.record(cfg, clog(s, 3));
  const GroupStats& g = *log.group(cfg);
  const render::Plot plot = jamming_plot(g);
  ASSERT_EQ(plot.series.size(), 4u);  // low, high, J_N, latest
  const auto& j = plot.series[2];
  ASSERT_EQ(j.x.size(), 2 * g.jamming.size());  // a staircase: two points per N
  for (size_t i = 0; i < g.jamming.size(); ++i) {
    EXPECT_EQ(j.x[2 * i], g.jamming[i].n);
    EXPECT_EQ(j.x[2 * i + 1], g.jamming[i].n + 1);
    EXPECT_EQ(j.y[2 * i], g.jamming[i].j.value);
    EXPECT_EQ(j.y[2 * i + 1], g.jamming[i].j.value);
  }
  for (size_t i = 0; i < j.x.size(); ++i) {
    EXPECT_LE(plot.series[0].y[i], j.y[i]);
    EXPECT_GE(plot.series[1].y[i], j.y[i]);
  }
  const auto& latest = plot.series[3];
  ASSERT_EQ(latest.x.size(), 1u);
  EXPECT_EQ(latest.x[0], 27);
  EXPECT_DOUBLE_EQ(latest.y[0], 2.0 / 3);   // J_27: the 3 and the 9
  EXPECT_EQ(plot.y.min, kJammingAxisJ[0]);  // padded: steps at 0 and 1 are inside the frame
  EXPECT_EQ(plot.y.max, kJammingAxisJ[1]);
}
