#include "avalanche_log.h"

#include <algorithm>
#include <sstream>

#include "clogbox/config_io.h"
#include "clogbox/protocol.h"

namespace clogbox::viewer {

std::string group_key(const Config& c) {
  // Every field from the engine's field table, so no setting can be forgotten; the seed is
  // deliberately absent (runs of one group differ by their seeds).
  // Parameters of a protocol that is not running change nothing, so they do not split groups.
  Config keyed = c;
  const Config defaults;
  keyed.seed = 0;
  for (const ProtocolInfo& p : protocols())
    if (p.id != c.protocol)
      for (const std::string& name : p.fields)
        set_config_field(keyed, name, get_config_field(defaults, name));
  return config_to_json(keyed, -1);
}

std::string group_label(const Config& c) {
  std::ostringstream os;
  os << shape_name(c.shape) << ", D = " << c.aperture;
  if (c.protocol != Protocol::kRefill) os << ", " << protocol_name(c.protocol);
  return os.str();
}

namespace {

void recompute(GroupStats& g, Protocol protocol) {
  // Every record has the group's shape and D, so journal_statistics gives exactly one group.
  const std::vector<GroupStatistics> all = journal_statistics(g.records, {}, protocol);
  g.stats = all.front();
  const Summary& s = g.stats.summary;
  g.runs = s.runs;
  g.clogs = s.clogs;
  g.censored = s.censored;
  g.unsettled = s.unsettled;
  g.dropped_first_of_fill = g.stats.dropped_first_of_fill;
  g.samples = g.stats.samples;
  g.mean_s = s.mean_s;
  g.mean_arch = s.mean_arch;
  g.histogram = size_distribution(g.samples, Binning::kLog, kHistogramBinsPerDecade);
  g.jamming.clear();
  int max_s = 0;
  for (const auto& a : g.samples) max_s = std::max(max_s, a.s);
  // J_N is a step function of N that only changes just above each observed s; N up to max s + 1
  // shows it reach its plateau.
  for (int n = 1; n <= max_s + 1; ++n) g.jamming.push_back({n, jamming_probability(g.samples, n)});
}

}  // namespace

void AvalancheLog::record(const Config& config, const RunResult& r) {
  GroupStats& g = groups_[group_key(config)];
  g.label = group_label(config);
  const RunKey key{config.shape, config.aperture, static_cast<int64_t>(g.records.size()),
                   r.avalanche};
  g.records.push_back(make_journal_record(key, r));
  if (r.outcome != Outcome::kUnsettled) {
    g.last_s = r.s;
    g.last_censored = r.censored;
  }
  recompute(g, config.protocol);
}

const GroupStats* AvalancheLog::group(const Config& config) const {
  auto it = groups_.find(group_key(config));
  return it == groups_.end() ? nullptr : &it->second;
}

int64_t AvalancheLog::total_recorded() const {
  int64_t n = 0;
  for (const auto& [key, g] : groups_) n += static_cast<int64_t>(g.records.size());
  return n;
}

int64_t AvalancheLog::total_runs() const {
  int64_t n = 0;
  for (const auto& [key, g] : groups_) n += g.runs;
  return n;
}

}  // namespace clogbox::viewer
