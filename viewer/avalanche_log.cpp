#include "avalanche_log.h"

#include <algorithm>
#include <sstream>

#include "clogbox/config_io.h"

namespace clogbox::viewer {

std::string group_key(const Config& c) {
  // Every field from the engine's field table, so no setting can be forgotten; the seed is
  // deliberately absent (runs of one group differ by their seeds).
  // Parameters of a protocol that is not running change nothing, so they do not split groups.
  Config keyed = c;
  const Config defaults;
  keyed.seed = 0;
  if (c.protocol != Protocol::kTap) {
    keyed.taps = defaults.taps;
    keyed.tap_intensity = defaults.tap_intensity;
    keyed.tap_duration = defaults.tap_duration;
  }
  if (c.protocol != Protocol::kUnclog) keyed.avalanches = defaults.avalanches;
  return config_to_json(keyed, -1);
}

std::string group_label(const Config& c) {
  std::ostringstream os;
  os << shape_name(c.shape) << ", D = " << c.aperture;
  if (c.protocol != Protocol::kRefill) os << ", " << protocol_name(c.protocol);
  return os.str();
}

namespace {

void recompute(GroupStats& g) {
  g.histogram = size_distribution(g.samples, Binning::kLog, kHistogramBinsPerDecade);
  g.jamming.clear();
  int max_s = 0;
  double sum = 0;
  for (const auto& s : g.samples) {
    max_s = std::max(max_s, s.size);
    sum += s.size;
  }
  g.mean_s = g.samples.empty() ? 0 : sum / static_cast<double>(g.samples.size());
  // J_N is a step function of N that only changes just above each observed s; N up to max s + 1
  // shows it reach its plateau.
  for (int n = 1; n <= max_s + 1; ++n) g.jamming.push_back({n, jamming_probability(g.samples, n)});
}

}  // namespace

void AvalancheLog::record(const Config& config, const RunResult& r) {
  GroupStats& g = groups_[group_key(config)];
  g.label = group_label(config);
  ++g.runs;
  if (r.outcome == Outcome::kUnsettled) {
    ++g.unsettled;
    return;
  }
  if (config.protocol == Protocol::kUnclog && r.first_of_fill) {
    ++g.dropped_first_of_fill;
    g.last_size = r.size;
    g.last_censored = r.censored;
    return;
  }
  g.samples.push_back({r.size, r.censored});
  g.last_size = r.size;
  g.last_censored = r.censored;
  if (r.outcome == Outcome::kClogged) {
    ++g.clogs;
    g.arch_sizes.push_back(static_cast<int>(r.arch.grains.size()));
  }
  if (r.censored) ++g.censored;
  recompute(g);
}

const GroupStats* AvalancheLog::group(const Config& config) const {
  auto it = groups_.find(group_key(config));
  return it == groups_.end() ? nullptr : &it->second;
}

int64_t AvalancheLog::total_runs() const {
  int64_t n = 0;
  for (const auto& [key, g] : groups_) n += g.runs;
  return n;
}

}  // namespace clogbox::viewer
