// `--precision H`: each (shape, D) point runs until the 95% Wilson intervals of its J_N are about
// +-H wide, by a two-stage design with an internal pilot.
//
// Stage 1, the pilot: run indices 0 .. m-1 of the point, m = min(min_runs, max_runs).
// The default m (default_pilot_runs) is the smallest pilot that can end the point by itself: m
// runs that all clog (J = 1 observed; J = 0 is the same by symmetry) give the planning value
// below from their own Wilson interval, and that value already needs no more than m trials for
// +-H. A smaller pilot is wasted on the points the rule saves most on, those at J = 0 or 1: it
// cannot stop them at the pilot, so they run past it to the same m or more anyway (an all-clog
// pilot of 50 at H = 0.025 asks for 414 runs; of 165, for 165). A larger one would spend runs
// on those points that the rule does not ask for. About 163 runs at H = 0.0253, 19 at 0.1637, 79
// at 0.05; clamped to max_runs, where it is the whole batch and nothing is saved.
// Stage 2: from the pilot alone, the point's final size n is fixed once and for all, and run
// indices m .. n-1 are added. The final intervals are Wilson intervals over all n runs, pilot
// included (an "internal pilot", Wittes & Brittain, Statistics in Medicine 9 (1990) 65-72).
//
// The size formula is the classical sample size for a binomial proportion with the Wilson
// interval's half-width (Wilson, JASA 22 (1927) 209-212):
//   w(p, n) = z sqrt(p (1 - p) n + z^2 / 4) / (n + z^2),   z = 1.96,
// which is exactly half the width of the Wilson interval of n trials whose observed fraction is p
// (and is strictly decreasing in n). n is the smallest number of trials with w(p, n) <= H.
// Which p: as in Stein's two-stage procedure (Ann. Math. Statist. 16 (1945) 243-258), the
// pilot estimates the variance that fixes the second stage's size; plugging in the pilot's
// estimate itself would undersize points whose pilot happens to look certain (a pilot of 20 with
// 20 clogs says J = 1, w = 0 at any n, yet J = 0.9 is quite plausible). So the planning value is
// the most variable J the pilot still allows, the end of its own 95% Wilson interval nearest 1/2
// (1/2 itself when the interval holds it), an upper confidence limit of p (1 - p) in the spirit of
// Browne (Statistics in Medicine 14 (1995) 1933-1940). The trials needed are converted to runs
// with the pilot's ratio of runs to trials (runs that never settled, and the dropped first
// avalanches of the unclog protocol, are not trials), then clamped to [m, max_runs]. With several
// N, a point takes the largest of their sizes.
//
// Determinism: the rule is evaluated at one fixed checkpoint of the canonical order, the end of
// a point's pilot, from the records of those run indices only. Threads, interruptions and resume
// cannot change which runs these are, so every session computes the same size for the point.
//
// What it guarantees: the final intervals are the ordinary Wilson intervals of n runs, n fixed
// before runs m .. n-1 were seen; their coverage stays close to the nominal 95% (the test
// simulates it on Bernoulli data). The reached half-width is usually <= H but not always: it is
// reported per point (summary.csv's halfwidth_J_N), never assumed.
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "clogbox/batch.h"
#include "clogbox/journal.h"
#include "clogbox/precision_rule.h"
#include "clogbox/statistics.h"

namespace clogbox {

constexpr double kWilsonZ95 = 1.959963984540054;

// Throws std::invalid_argument with one line naming the bad value and what is allowed:
// halfwidth in (0, 0.5], min_runs >= 1, min_runs <= max_runs, ns not empty.
void check_precision_rule(const PrecisionRule& rule);

// w(p, n) above; n >= 1, 0 <= p <= 1.
double wilson_halfwidth(double p, int64_t n, double z = kWilsonZ95);
// The smallest n in [1, cap] with w(p, n) <= h, or cap when there is none.
int64_t trials_for_halfwidth(double p, double h, int64_t cap, double z = kWilsonZ95);
// The end of the 95% Wilson interval of `pilot` nearest 1/2, or 1/2 when it lies inside.
double planning_value(const Proportion& pilot);

// The runs of the pilot: min(min_runs, max_runs).
int64_t pilot_runs(const PrecisionRule& rule);
// The default --min-runs for half-width h in (0, 0.5] and max_runs >= 1: the smallest m >= 1 with
// trials_for_halfwidth(planning_value(m clogs in m), h, m + 1) <= m (see the top), or max_runs
// when that m exceeds it.
int64_t default_pilot_runs(double h, int64_t max_runs);
// A point's final size from the summary of its pilot (summarize() over the pilot's runs, with the
// rule's ns): as described at the top. A pilot with no trials at all gives max_runs.
int64_t runs_target(const PrecisionRule& rule, const Summary& pilot);

// The final size of every point of `sweep` whose pilot is wholly in `records` (a run counts once
// its sequence ended); points whose pilot is unfinished are absent.
std::map<PointKey, int64_t> precision_targets(const PrecisionRule& rule, const Sweep& sweep,
                                              const std::vector<JournalRecord>& records);

// plan_work() of `sweep` (sweep.runs = max_runs) and `shard`, but each point only up to its
// target, or up to the pilot's end where it has none yet; minus `done`. Same order as plan_work.
std::vector<WorkUnit> plan_precision_work(const PrecisionRule& rule, const Sweep& sweep,
                                          ShardSpec shard,
                                          const std::map<PointKey, int64_t>& targets,
                                          const std::set<RunKey>& done = {});

}  // namespace clogbox
