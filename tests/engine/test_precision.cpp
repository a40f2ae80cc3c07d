// The --precision rule (precision.h): the size formula, the stops of synthetic journals at
// J = 0, 0.5, 0.98 and 1, the plan it gives, and the coverage of the final intervals on made-up
// Bernoulli data.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

#include "clogbox/precision.h"

using namespace clogbox;

namespace {

// The formula written out again, searched linearly (the engine bisects).
int64_t smallest_n(double p, double h, int64_t cap) {
  const double z = 1.959963984540054;
  for (int64_t n = 1; n <= cap; ++n) {
    const double nn = static_cast<double>(n);
    if (z * std::sqrt(p * (1 - p) * nn + z * z / 4) / (nn + z * z) <= h) return n;
  }
  return cap;
}

// The pilot's planning value, written out: the Wilson end nearest 1/2.
double plan_p(int64_t k, int64_t n) {
  const Proportion w = wilson_interval(k, n);
  if (w.high < 0.5) return w.high;
  if (w.low > 0.5) return w.low;
  return 0.5;
}

// A journal of `runs` refill runs of one point: the first `clogged` of every 50 clog at s = 3
// (below every N), the rest discharge the silo (censored), so J_N = clogged / 50 for every N.
std::vector<JournalRecord> journal(Shape shape, double d, int64_t runs, int clogged_per_50) {
  std::vector<JournalRecord> out;
  for (int64_t run = 0; run < runs; ++run) {
    JournalRecord r;
    r.shape = shape;
    r.aperture = d;
    r.run = run;
    const bool clog = run % 50 < clogged_per_50;
    r.outcome = clog ? Outcome::kClogged : Outcome::kDischarged;
    r.censored = !clog;
    r.s = clog ? 3 : 60;
    out.push_back(r);
  }
  return out;
}

Sweep one_point(Shape shape, double d, int64_t runs) { return Sweep{{shape}, {d}, runs}; }

}  // namespace

TEST(Precision, HalfWidthFormulaIsHalfTheWilsonIntervalAndDecreases) {
  for (int64_t n : {1, 7, 50, 1500})
    for (int64_t k : {int64_t{0}, n / 3, n}) {
      const Proportion w = wilson_interval(k, n);
      EXPECT_NEAR(wilson_halfwidth(double(k) / double(n), n), (w.high - w.low) / 2, 1e-12);
    }
  for (double p : {0.0, 0.02, 0.3, 0.5, 1.0})
    for (int64_t n = 1; n < 3000; ++n)
      ASSERT_LT(wilson_halfwidth(p, n + 1), wilson_halfwidth(p, n));
  for (double p : {0.0, 0.02, 0.3, 0.5})
    for (double h : {0.01, 0.025, 0.1, 0.5})
      EXPECT_EQ(trials_for_halfwidth(p, h, 100000), smallest_n(p, h, 100000)) << p << " " << h;
  EXPECT_EQ(trials_for_halfwidth(0.5, 0.001, 500), 500);  // out of reach: the cap
}

TEST(Precision, SyntheticJournalsStopWhereTheFormulaSays) {
  const PrecisionRule rule{0.025, 50, 1500, {15, 50}};
  struct Case {
    int clogged_per_50;  // J = clogged / 50 in the pilot
    int64_t expected;
  };
  // J = 0 and J = 1: the pilot's Wilson interval is [0, 0.071] or [0.929, 1].
  const std::vector<Case> cases = {
      {0, smallest_n(plan_p(0, 50), 0.025, 1501)},
      {25, 1500},  // J = 0.5 needs 1533 runs for +-0.025: the cap
      {49, smallest_n(plan_p(49, 50), 0.025, 1501)},
      {50, smallest_n(plan_p(50, 50), 0.025, 1501)},
  };
  for (const Case& c : cases) {
    const auto records = journal(Shape::kSquare, 3.5, 50, c.clogged_per_50);
    const auto targets = precision_targets(rule, one_point(Shape::kSquare, 3.5, 1500), records);
    ASSERT_EQ(targets.size(), 1u);
    EXPECT_EQ(targets.begin()->second, c.expected) << "J = " << c.clogged_per_50 / 50.0;
  }
  // The numbers themselves: what a reader of the docs can check by hand.
  EXPECT_EQ(cases[0].expected, cases[3].expected);  // symmetric in J <-> 1 - J
  EXPECT_EQ(cases[0].expected, 414);
  EXPECT_EQ(cases[2].expected, 580);
}

TEST(Precision, UnfinishedPilotHasNoTargetAndPlansOnlyThePilot) {
  const PrecisionRule rule{0.05, 20, 400, {15}};
  const Sweep sweep{{Shape::kDisk, Shape::kSquare}, {3, 4}, 400};
  std::vector<JournalRecord> records = journal(Shape::kDisk, 3, 20, 50);  // disk D=3: J = 1
  const auto part = journal(Shape::kSquare, 4, 19, 25);                   // 19 of 20: unfinished
  records.insert(records.end(), part.begin(), part.end());
  const auto targets = precision_targets(rule, sweep, records);
  ASSERT_EQ(targets.size(), 1u);
  const int64_t disk3 = targets.at({Shape::kDisk, 3.0});
  EXPECT_EQ(disk3, smallest_n(plan_p(20, 20), 0.05, 401));
  // Planned: disk D=3 up to its target, the three other points up to the pilot's end.
  std::map<PointKey, int64_t> count;
  for (const auto& u : plan_precision_work(rule, sweep, {0, 1}, targets))
    for (double d : u.apertures) ++count[{u.shape, d}];
  EXPECT_EQ(count[PointKey(Shape::kDisk, 3.0)], disk3);
  EXPECT_EQ(count[PointKey(Shape::kDisk, 4.0)], 20);
  EXPECT_EQ(count[PointKey(Shape::kSquare, 4.0)], 20);
  // Shards split the same plan: together they hold each planned run exactly once.
  int64_t sharded = 0;
  for (int i = 0; i < 3; ++i)
    sharded += count_runs(plan_precision_work(rule, sweep, {i, 3}, targets));
  EXPECT_EQ(sharded, disk3 + 3 * 20);
}

TEST(Precision, RunsThatAreNotTrialsAreMadeUpFor) {
  // A quarter of the pilot never settled: 30 trials in 40 runs, so the runs needed are the
  // trials needed times 40 / 30.
  const PrecisionRule rule{0.05, 40, 1000, {15}};
  auto records = journal(Shape::kHexagon, 3, 40, 50);
  for (auto& r : records)
    if (r.run % 4 == 3) r.outcome = Outcome::kUnsettled, r.censored = false;
  const auto targets = precision_targets(rule, one_point(Shape::kHexagon, 3, 1000), records);
  const int64_t trials = smallest_n(plan_p(30, 30), 0.05, 1000);
  EXPECT_EQ(targets.at({Shape::kHexagon, 3.0}), (trials * 40 + 29) / 30);
}

TEST(Precision, DefaultPilotIsTheSmallestThatAnAllClogOutcomeEnds) {
  // By the definition, with the formula written out: m clogs in m need at most m trials, m - 1
  // clogs in m - 1 more than m - 1.
  const auto ends_itself = [](int64_t m, double h) {
    return smallest_n(plan_p(m, m), h, m + 1) <= m;
  };
  for (double h : {0.0253, 0.025, 0.05, 0.1, 0.1637, 0.25}) {
    const int64_t m = default_pilot_runs(h, 100000);
    EXPECT_TRUE(ends_itself(m, h)) << h;
    if (m > 1) {
      EXPECT_FALSE(ends_itself(m - 1, h)) << h;
    }
    // Such a pilot is its point's final size; no clog at all (J = 0) is the same by symmetry.
    const PrecisionRule rule{h, m, 100000, {15}};
    for (int clogged : {50, 0}) {
      const auto records = journal(Shape::kDisk, 3, m, clogged);
      EXPECT_EQ(precision_targets(rule, one_point(Shape::kDisk, 3, 100000), records)
                    .at({Shape::kDisk, 3.0}),
                m)
          << h << " " << clogged;
    }
  }
  // The numbers docs/cli.md and precision.h quote.
  EXPECT_EQ(default_pilot_runs(0.0253, 1500), 163);
  EXPECT_EQ(default_pilot_runs(0.025, 1500), 165);
  EXPECT_EQ(default_pilot_runs(0.05, 1500), 79);
  EXPECT_EQ(default_pilot_runs(0.1637, 1500), 19);
  EXPECT_EQ(default_pilot_runs(0.5, 1500), 1);  // one run at +-0.5 says everything asked
  // Clamped to max-runs: a pilot that is the whole batch.
  EXPECT_EQ(default_pilot_runs(0.025, 100), 100);
  EXPECT_EQ(default_pilot_runs(0.025, 164), 164);
  EXPECT_EQ(default_pilot_runs(0.025, 165), 165);
  EXPECT_EQ(default_pilot_runs(0.025, 166), 165);
  EXPECT_EQ(default_pilot_runs(0.1637, 1), 1);
}

TEST(Precision, RuleValuesAreChecked) {
  EXPECT_NO_THROW(check_precision_rule({0.5, 1, 1, {15}}));
  for (const PrecisionRule& bad :
       {PrecisionRule{0, 10, 100, {15}}, PrecisionRule{0.6, 10, 100, {15}},
        PrecisionRule{NAN, 10, 100, {15}}, PrecisionRule{0.1, 0, 100, {15}},
        PrecisionRule{0.1, 200, 100, {15}}, PrecisionRule{0.1, 1, 5, {}}})
    EXPECT_THROW(check_precision_rule(bad), std::invalid_argument);
}

// Made-up Bernoulli data: for each true J, many replications of the whole two-stage design
// (pilot of 30, and the default pilot of 79; final size from the rule, H = 0.05, cap 400), and
// how often the final Wilson interval covers the true J. Seeded, so the counts are the same on
// every machine. Tolerance: even at a fixed n the Wilson interval's coverage oscillates around 95%,
// down to about 93% for some (J, n) (Brown, Cai and DasGupta, Statistical Science 16 (2001)
// 101-133), and 2000 replications have a Monte Carlo standard error of 0.5%; so each J must be
// covered at least 92% (and at most 99.5%) of the time, and the mean over the J values must lie
// within 94-96%. A rule that peeks (stops when the interval first gets narrow) or computes the
// final interval from the second stage alone would fall outside.
namespace {

void expect_coverage_about_95_percent(const PrecisionRule& rule) {
  std::mt19937_64 rng(20261215);
  auto bernoulli = [&](double p) { return double(rng() >> 11) * 0x1.0p-53 < p; };
  const std::vector<double> js = {0.01, 0.02, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 0.8, 0.9, 0.95, 0.98};
  const int reps = 2000;
  double sum = 0;
  for (double j : js) {
    int covered = 0;
    for (int rep = 0; rep < reps; ++rep) {
      int64_t k = 0;
      for (int64_t i = 0; i < rule.min_runs; ++i) k += bernoulli(j);
      Summary pilot;
      pilot.runs = rule.min_runs;
      pilot.jamming[15] = wilson_interval(k, rule.min_runs);
      const int64_t n = runs_target(rule, pilot);
      ASSERT_GE(n, rule.min_runs);
      ASSERT_LE(n, rule.max_runs);
      for (int64_t i = rule.min_runs; i < n; ++i) k += bernoulli(j);
      const Proportion w = wilson_interval(k, n);
      covered += w.low <= j && j <= w.high;
    }
    const double coverage = double(covered) / reps;
    EXPECT_GE(coverage, 0.92) << "J = " << j;
    EXPECT_LE(coverage, 0.995) << "J = " << j;
    sum += coverage;
  }
  const double mean = sum / double(js.size());
  EXPECT_GE(mean, 0.94);
  EXPECT_LE(mean, 0.96);
}

}  // namespace

TEST(Precision, FinalIntervalsCoverTheTrueJAbout95PercentOfTheTime) {
  for (int64_t pilot : {int64_t{30}, default_pilot_runs(0.05, 400)}) {
    SCOPED_TRACE("pilot of " + std::to_string(pilot));
    expect_coverage_about_95_percent(PrecisionRule{0.05, pilot, 400, {15}});
  }
}
