// The two-stage stopping rule of `--precision` (formulas and references in precision.h).
#include "clogbox/precision.h"

#include <algorithm>
#include <cmath>

#include "clogbox/number_format.h"

namespace clogbox {

void check_precision_rule(const PrecisionRule& r) {
  if (!(r.halfwidth > 0 && r.halfwidth <= 0.5))
    throw std::invalid_argument("--precision: " + format_double(r.halfwidth) +
                                "; allowed: a half-width in (0, 0.5]");
  if (r.min_runs < 1)
    throw std::invalid_argument("--min-runs: " + std::to_string(r.min_runs) +
                                "; allowed: integers >= 1");
  if (r.min_runs > r.max_runs)
    throw std::invalid_argument("--min-runs: " + std::to_string(r.min_runs) +
                                " is more than --max-runs " + std::to_string(r.max_runs) +
                                "; allowed: min-runs <= max-runs");
  if (r.ns.empty()) throw std::invalid_argument("--precision: needs at least one --N");
}

double wilson_halfwidth(double p, int64_t n, double z) {
  const double nn = static_cast<double>(n);
  return z * std::sqrt(p * (1 - p) * nn + z * z / 4) / (nn + z * z);
}

int64_t trials_for_halfwidth(double p, double h, int64_t cap, double z) {
  if (cap < 1 || wilson_halfwidth(p, cap, z) > h) return std::max<int64_t>(cap, 1);
  // w(p, n) decreases strictly in n (precision.h), so bisect for the first n with w <= h.
  int64_t lo = 1, hi = cap;  // w(p, hi) <= h
  while (lo < hi) {
    const int64_t mid = lo + (hi - lo) / 2;
    if (wilson_halfwidth(p, mid, z) <= h)
      hi = mid;
    else
      lo = mid + 1;
  }
  return lo;
}

double planning_value(const Proportion& pilot) {
  if (pilot.low <= 0.5 && pilot.high >= 0.5) return 0.5;
  return pilot.high < 0.5 ? pilot.high : pilot.low;
}

int64_t pilot_runs(const PrecisionRule& rule) { return std::min(rule.min_runs, rule.max_runs); }

int64_t default_pilot_runs(double h, int64_t max_runs) {
  // An all-clog pilot of m runs ends the point by itself when it needs at most m trials.
  const auto ends_itself = [h](int64_t m) {
    return trials_for_halfwidth(planning_value(wilson_interval(m, m)), h, m + 1) <= m;
  };
  // The planning value of m clogs in m, the lower end of their Wilson interval, grows with m, so
  // the trials it needs shrink while m grows: ends_itself is false up to some m, then true.
  if (max_runs < 1 || !ends_itself(max_runs)) return std::max<int64_t>(max_runs, 1);
  int64_t lo = 1, hi = max_runs;  // ends_itself(hi)
  while (lo < hi) {
    const int64_t mid = lo + (hi - lo) / 2;
    if (ends_itself(mid))
      hi = mid;
    else
      lo = mid + 1;
  }
  return lo;
}

int64_t runs_target(const PrecisionRule& rule, const Summary& pilot) {
  const int64_t m = pilot_runs(rule);
  int64_t target = m;
  for (int n : rule.ns) {
    const auto it = pilot.jamming.find(n);
    if (it == pilot.jamming.end() || it->second.trials == 0) return rule.max_runs;
    const Proportion& j = it->second;
    // Trials per run can differ from 1 (unsettled runs; unclog sequences): the pilot's ratio
    // converts. The cap on trials is the cap on runs converted the same way, plus one.
    const int64_t cap = rule.max_runs * j.trials / m + 1;
    const int64_t trials = trials_for_halfwidth(planning_value(j), rule.halfwidth, cap);
    const int64_t runs = (trials * m + j.trials - 1) / j.trials;
    target = std::max(target, runs);
  }
  return std::clamp(target, m, rule.max_runs);
}

std::map<PointKey, int64_t> precision_targets(const PrecisionRule& rule, const Sweep& sweep,
                                              const std::vector<JournalRecord>& records) {
  const int64_t m = pilot_runs(rule);
  std::map<PointKey, std::vector<JournalRecord>> pilots;
  std::map<PointKey, std::set<int64_t>> finished;  // run indices of the pilot whose sequence ended
  for (const auto& r : records) {
    if (r.run >= m) continue;
    pilots[{r.shape, r.aperture}].push_back(r);
    if (r.sequence_end) finished[{r.shape, r.aperture}].insert(r.run);
  }
  std::map<PointKey, int64_t> out;
  for (Shape shape : sweep.shapes) {
    for (double d : sweep.apertures) {
      const PointKey key{shape, d};
      if (static_cast<int64_t>(finished[key].size()) < m) continue;  // pilot unfinished
      const auto groups = journal_statistics(pilots[key], rule.ns);
      out[key] = runs_target(rule, groups.at(0).summary);
    }
  }
  return out;
}

std::vector<WorkUnit> plan_precision_work(const PrecisionRule& rule, const Sweep& sweep,
                                          ShardSpec shard,
                                          const std::map<PointKey, int64_t>& targets,
                                          const std::set<RunKey>& done) {
  // The runs beyond each point's limit are handed to plan_work as if done, so the canonical
  // order and the shard of every unit stay exactly plan_work's.
  std::set<RunKey> skip = done;
  for (Shape shape : sweep.shapes) {
    for (double d : sweep.apertures) {
      const auto it = targets.find({shape, d});
      const int64_t limit = it != targets.end() ? it->second : pilot_runs(rule);
      for (int64_t run = limit; run < sweep.runs; ++run) skip.insert({shape, d, run});
    }
  }
  return plan_work(sweep, shard, skip);
}

}  // namespace clogbox
