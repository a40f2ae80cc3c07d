#include "clogbox/batch_targets.h"

#include <cstdio>
#include <set>

#include "clogbox/batch_files.h"
#include "clogbox/number_format.h"

namespace clogbox {

std::map<PointKey, int64_t> known_targets(const BatchManifest& manifest,
                                          const std::vector<JournalRecord>& records) {
  std::map<PointKey, int64_t> out;
  if (manifest.precision.enabled()) {
    out = precision_targets(manifest.precision, manifest.sweep, records);
    out.insert(manifest.targets.begin(), manifest.targets.end());
    return out;
  }
  for (Shape shape : manifest.sweep.shapes)
    for (double d : manifest.sweep.apertures) out[{shape, d}] = manifest.sweep.runs;
  return out;
}

void merge_targets(std::map<PointKey, int64_t>& into, const std::string& into_source,
                   const std::map<PointKey, int64_t>& more, const std::string& more_source) {
  for (const auto& [point, runs] : more) {
    const auto [it, added] = into.emplace(point, runs);
    if (!added && it->second != runs)
      throw BatchError(shape_name(point.first) + " D=" + format_double(point.second) + ": " +
                       std::to_string(it->second) + " runs in " + into_source + " vs " +
                       std::to_string(runs) + " in " + more_source +
                       "; the same pilot cannot fix two sizes (edited files?)");
  }
}

std::vector<WorkUnit> units_to_run(const BatchManifest& manifest,
                                   const std::vector<JournalRecord>& records) {
  // A run is done once its sequence ended (unclog: a cut sequence is run again).
  std::set<RunKey> done;
  for (const auto& r : records)
    if (r.sequence_end) done.insert({r.shape, r.aperture, r.run});
  if (!manifest.precision.enabled()) return plan_work(manifest.sweep, manifest.shard, done);
  return plan_precision_work(manifest.precision, manifest.sweep, manifest.shard,
                             known_targets(manifest, records), done);
}

int64_t planned_runs(const BatchManifest& manifest, const std::map<PointKey, int64_t>& targets) {
  std::map<PointKey, int64_t> limits = targets;
  for (Shape shape : manifest.sweep.shapes)
    for (double d : manifest.sweep.apertures)
      limits.emplace(PointKey{shape, d}, manifest.sweep.runs);
  // The points' limits as a precision plan of the whole shard: what plan_work would give with
  // every point cut at its limit.
  PrecisionRule rule = manifest.precision;
  rule.max_runs = manifest.sweep.runs;
  if (rule.min_runs < 1) rule.min_runs = rule.max_runs;
  return count_runs(plan_precision_work(rule, manifest.sweep, manifest.shard, limits));
}

void set_runs_targets(std::vector<GroupStatistics>& groups,
                      const std::map<PointKey, int64_t>& targets) {
  for (auto& g : groups) {
    const auto it = targets.find({g.shape, g.aperture});
    g.runs_target = it != targets.end() ? it->second : 0;
  }
}

std::string target_lines(const std::string& command, const PrecisionRule& rule,
                         const std::map<PointKey, int64_t>& before,
                         const std::map<PointKey, int64_t>& fresh,
                         const std::vector<JournalRecord>& records) {
  const int64_t m = pilot_runs(rule);
  std::vector<JournalRecord> pilot;
  for (const auto& r : records)
    if (r.run < m) pilot.push_back(r);
  std::string out;
  for (const auto& g : journal_statistics(pilot, rule.ns)) {
    const auto it = fresh.find({g.shape, g.aperture});
    if (it == fresh.end() || before.count(it->first)) continue;
    out += "clogbox " + command + ": precision +-" + format_double(rule.halfwidth) + ": " +
           shape_name(g.shape) + " D=" + format_double(g.aperture) + ": pilot of " +
           std::to_string(m) + " runs";
    for (int n : rule.ns) {
      const Proportion& j = g.summary.jamming.at(n);
      char buf[96];
      std::snprintf(buf, sizeof buf, ", J_%d %.3f [%.3f,%.3f]", n, j.value, j.low, j.high);
      out += buf;
    }
    out += " -> " + std::to_string(it->second) + " runs\n";
  }
  return out;
}

}  // namespace clogbox
